#pragma once
// The element tests' sample (element.hpp): grains between six moving planes,
// and the servo that drives each plane. Private to the module.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>

#include "silo/dem/engine.hpp"
#include "silo/element/element.hpp"

namespace silo::element {

// The planes in dem::Walls::planes order.
enum Face : std::size_t { x_lo = 0, x_hi, y_lo, y_hi, z_lo, z_hi };
inline constexpr std::size_t kFaces = 6;

// Servo gains: a face moves at the full cap while its stress is 1/G off
// the target, proportionally below. The sample's response time
// sigma / (M eps_cap G) must stay well above the time a stress wave takes
// through the box, or the servo rings: at the loading's cap (I ~ 1e-4) a
// gain of 4 keeps it so, at the preparation's (I ~ 1e-2) only about 1.
inline constexpr double kLoadingGain = 4.0, kPreparationGain = 1.0;

// How a face moves. `stress`: a servo towards the target stress (Pa), at a
// strain rate of at most the run's cap; `strain_rate`: the box's extent
// along the face's axis shortens at this rate (1/s; negative: lengthens);
// both share the rate with the opposite face when that one moves too.
struct Drive {
  enum Mode : std::uint8_t { fixed, stress, strain_rate } mode = fixed;
  double value = 0.0;
};
using Drives = std::array<Drive, kFaces>;

class Box {
 public:
  // The config's grains on a jittered simple-cubic lattice at a packing of
  // about 0.15 with random velocities (dem.initial_speed), seeded by
  // dem.seed, frictionless planes at its faces, no gravity. The grain
  // friction is `mu`.
  Box(const dem::DemParams& p, double d_m, double rho_kg_m3, std::uint64_t grains, double mu);

  dem::Engine& engine() { return engine_; }
  const dem::Engine& engine() const { return engine_; }
  double t_contact_s() const { return t_contact_s_; }
  double d_m() const { return d_m_; }
  double rho_kg_m3() const { return rho_; }

  // The state now. The Love-Weber tensor, the unbalanced force, overlap and
  // coordination are those of the last recording step.
  BoxMeasure measure() const;
  std::array<double, 3> lengths_m() const;

  // Steps with the faces driven (stress servos capped at eps_cap_1_s) until
  // `done` holds at a check or max_time_s more has passed; false on the time
  // limit. A check is a recording step: the next step is one when
  // `check_next()` says so. The planes are at rest when it returns.
  bool run(const Drives& drives, double eps_cap_1_s, double max_time_s,
           const std::function<bool()>& check_next, const std::function<bool(const BoxMeasure&)>& done);
  // check_next for a check every n steps.
  std::function<bool()> every(std::uint64_t n) const {
    return [this, n] { return (engine_.steps() + 1) % n == 0; };
  }

  // The stress servos' gain (box.cpp): a face moves at the full cap while
  // its stress is 1/gain of the target off it.
  void set_gain(double gain) { gain_ = gain; }

  // A stress servo is at rest: every stress-driven face within `tolerance`
  // of its target and the unbalanced-force ratio below `unbalanced`.
  static bool at_rest(const Drives& drives, const BoxMeasure& m, double tolerance, double unbalanced);

 private:
  std::array<double, kFaces> face_stress_Pa() const;
  void drive(const Drives& drives, double eps_cap_1_s);
  void stop_planes();

  // Set by the engine's construction (make_engine), so declared before it.
  double t_contact_s_ = 0.0, solid_volume_m3_ = 0.0;
  dem::Engine engine_;
  double d_m_ = 0.0, rho_ = 0.0;
  double gain_ = kLoadingGain;
};

// A fresh box for a test of `e`: its grains at element.prep_friction.
inline Box test_box(const dem::DemParams& p, double d_m, double rho_kg_m3, const ElementParams& e) {
  return Box(p, d_m, rho_kg_m3, e.grains, e.prep_friction.value_or(p.friction));
}

// Every face's servo to `stress_Pa`, at the strain-rate cap `cap_1_s`,
// until the sample is at rest (Box::at_rest at element.tolerance and
// `unbalanced`); false on element.max_time.
bool rest_isotropic(Box& box, double stress_Pa, double cap_1_s, const ElementParams& e, double unbalanced);

// The isotropic compression of a test_box to `stress_Pa` at the
// preparation's rate cap, then at rest (dem.settle_unbalanced); the
// friction then switched to dem.friction.
Preparation prepare(Box& box, double stress_Pa, const dem::DemParams& p, const ElementParams& e);

// Strain rate at which a sample of grains d, rho_s under mean stress p has
// the inertial number I.
inline double strain_rate_at(double inertial, double d_m, double rho_kg_m3, double p_Pa) {
  return inertial * std::sqrt(p_Pa / rho_kg_m3) / d_m;
}
inline double inertial_at(double strain_rate_1_s, double d_m, double rho_kg_m3, double p_Pa) {
  return p_Pa > 0.0 ? std::abs(strain_rate_1_s) * d_m / std::sqrt(p_Pa / rho_kg_m3) : 0.0;
}

}  // namespace silo::element
