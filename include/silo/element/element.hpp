#pragma once
// Element tests (issue 22, docs/elements.md): a box of the config's grains
// (sizes, contact law, friction) between six frictionless moving planes,
// without gravity, compressed isotropically by the DEM itself and then
// loaded as a laboratory sample is:
//  * oedometer: rigid side walls, the lid driven to a series of vertical
//    stresses, loading and unloading: K0 = sigma_h / sigma_v at each;
//  * triaxial: side walls held at a confining stress by a servo, the lid
//    pressed at a constant strain rate to max_strain: deviator, volumetric
//    strain and mobilised friction against axial strain, per confining
//    stress; peak and critical-state friction angles from the Mohr circles,
//    the dilatancy angle.
// Stresses are compressive positive, strains compressive positive. Every
// loading runs at a strain rate capped by the inertial number
// I = eps_dot d / sqrt(p / rho_s) (element.inertial_number), so that the
// test is quasi-static (I < 1e-3 is checked and reported).

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "silo/dem/params.hpp"

namespace silo::element {

struct ElementParams {
  std::uint64_t grains = 3000;         // element.grains
  double inertial_number = 2e-4;       // element.inertial_number: the loading's cap on I
  double prep_inertial_number = 5e-3;  // element.prep_inertial_number: the isotropic compression's
  std::optional<double>
      prep_friction;  // element.prep_friction: grain friction while compressed (absent: dem.friction)
  std::vector<double> stresses_Pa{1e4, 2e4, 4e4};  // element.stresses: oedometer levels (then back down)
  std::vector<double> confining_Pa{1e4, 2e4};      // element.confining: triaxial confining stresses
  double max_strain = 0.2;                         // element.max_strain: the triaxial's axial strain
  // element.wave_pressures: the wave test's confining stresses; element.wave_laws:
  // the contact laws it runs (dem.contact keywords); element.wave_speed: the
  // piston's speed over sqrt(p / rho_s)
  std::vector<double> wave_pressures_Pa{2.5e3, 1e4, 4e4};
  std::vector<std::string> wave_laws{"hooke", "hertz"};
  double wave_speed = 2e-3;
  double tolerance = 0.01;   // element.tolerance: relative stress error of a servo at rest
  double max_time_s = 10.0;  // element.max_time: time limit of one stage (s)
};

// Throws InputError naming the element.* key, the value and the limit.
void validate(const ElementParams& e);

// The state of the box at one moment.
struct BoxMeasure {
  double time_s = 0.0;
  std::array<double, 6> face_Pa{};   // normal stress on x-, x+, y-, y+, z-, z+ (compressive positive)
  std::array<double, 3> length_m{};  // box extents along x, y, z
  std::array<double, 6>
      love_weber_Pa{};        // xx, yy, zz, xy, xz, yz over the box (grains' contacts, walls' included)
  double packing = 0.0;       // solid volume / box volume
  double unbalanced = 0.0;    // unbalanced-force ratio
  double overlap_d = 0.0;     // mean contact overlap / d
  double coordination = 0.0;  // contacts per grain (walls' counted once)
  double asymmetry_Pa = 0.0;  // largest antisymmetric component of the unsymmetrised Love-Weber sum
  double sigma_h_Pa() const { return 0.25 * (face_Pa[0] + face_Pa[1] + face_Pa[2] + face_Pa[3]); }
  double sigma_v_Pa() const { return 0.5 * (face_Pa[4] + face_Pa[5]); }
  double mean_Pa() const {  // p = (sigma_1 + sigma_2 + sigma_3) / 3: the six faces' mean
    return (face_Pa[0] + face_Pa[1] + face_Pa[2] + face_Pa[3] + face_Pa[4] + face_Pa[5]) / 6.0;
  }
};

// The isotropically compressed sample that a test starts from.
struct Preparation {
  double stress_Pa = 0.0;
  double friction = 0.0;  // grain friction while compressed
  bool converged = false;
  std::uint64_t steps = 0;
  BoxMeasure at_end;
};

struct OedometerLevel {
  bool loading = true;
  double target_Pa = 0.0;
  bool converged = false;     // the lid's stress within tolerance and the sample at rest before max_time
  double axial_strain = 0.0;  // of the box height since the preparation
  double max_inertial = 0.0;  // largest I while the lid moved towards this level
  BoxMeasure at_rest;
  double K0() const { return at_rest.sigma_h_Pa() / at_rest.sigma_v_Pa(); }
};

struct OedometerResult {
  Preparation prep;
  std::vector<OedometerLevel> levels;
  double dt_s = 0.0, t_contact_s = 0.0;
  std::uint64_t steps = 0;
};

struct TriaxialPoint {
  double axial_strain = 0.0, volumetric_strain = 0.0;  // compressive positive, of the box since preparation
  double sigma_1_Pa = 0.0, sigma_3_Pa = 0.0;           // the lid's and the side walls' mean stress
  double sin_phi = 0.0;                                // (s1 - s3) / (s1 + s3)
  double inertial = 0.0;
  BoxMeasure box;
};

struct TriaxialRun {
  double confining_Pa = 0.0;
  Preparation prep;
  std::vector<TriaxialPoint> curve;  // every element.max_strain / 200 of axial strain
  bool complete = false;             // reached max_strain before max_time
  // Of this confining stress (cohesionless: sin phi = (s1 - s3) / (s1 + s3)):
  double phi_peak_deg = 0.0, strain_at_peak = 0.0;
  double phi_cs_deg = 0.0;         // mean over the last quarter of the strain range
  double phi_cs_spread_deg = 0.0;  // its standard deviation there
  double psi_deg = 0.0;            // dilatancy angle at the peak: sin psi = -d e_v / (2 d e_1 - d e_v)
  double max_inertial = 0.0;
};

// The Mohr-Coulomb envelope through the circles (s, t) = ((s1+s3)/2, (s1-s3)/2):
// t = s sin phi + c cos phi, least squares (two or more circles); with one,
// c = 0.
struct Envelope {
  double phi_deg = 0.0, cohesion_Pa = 0.0;
  bool determined = false;  // two or more circles at distinct s
};

struct TriaxialResult {
  std::vector<TriaxialRun> runs;
  Envelope peak, critical;
  double dt_s = 0.0, t_contact_s = 0.0;
  std::uint64_t steps = 0;
};

// One wave through one sample: the x- face pushed in at a constant speed,
// the others held; the front's time of flight from the x- face (its stress
// rise at half its step A) to the x+ face (its rise to A, half the doubled
// step a rigid face sees).
struct WaveRun {
  std::string law;
  double pressure_Pa = 0.0;
  Preparation prep;
  double length_m = 0.0;                      // along x, the path
  double piston_m_s = 0.0;                    // the x- face's speed
  double step_Pa = 0.0;                       // A: the x- face's stress step when the front reaches x+
  double t_depart_s = 0.0, t_arrive_s = 0.0;  // since the push began
  double speed_m_s = 0.0;                     // length / (t_arrive - t_depart)
  double strain_amplitude = 0.0;              // piston speed / wave speed
  bool arrived = false;                       // the front reached x+ within element.max_time
};

// Per law: the speed against p fitted as c ~ p^n (least squares in logs).
// `fabric_exponent`: the same fit of c / F(z, phi), the effective medium's
// own dependence on the coordination z and packing phi (F = sqrt(z) for
// linear contacts, (phi z)^(1/3) / sqrt(phi) for Hertz: Walton 1987, Makse
// et al. 2004), i.e. the exponent at a fixed fabric, which is what the
// medium's p^0 and p^(1/6) predict.
struct WaveFit {
  std::string law;
  double exponent = 0.0, exponent_se = 0.0;  // se: 0 with two pressures
  double fabric_exponent = 0.0, fabric_exponent_se = 0.0;
  bool determined = false;  // two or more arrivals at distinct p
};
// F(z, phi) above, for a dem.contact keyword.
double fabric_factor(const std::string& law, double coordination, double packing);

struct WaveResult {
  std::vector<WaveRun> runs;
  std::vector<WaveFit> fits;
  std::uint64_t steps = 0;
};

// A progress line's content (between stages, and every output step).
using ProgressFn = std::function<void(const std::string&)>;

OedometerResult run_oedometer(const dem::DemParams& p, double d_m, double rho_kg_m3, const ElementParams& e,
                              const ProgressFn& progress = {});
TriaxialResult run_triaxial(const dem::DemParams& p, double d_m, double rho_kg_m3, const ElementParams& e,
                            const ProgressFn& progress = {});
WaveResult run_wave(const dem::DemParams& p, double d_m, double rho_kg_m3, const ElementParams& e,
                    const ProgressFn& progress = {});
// ln c = n ln p + b by least squares over the points (p, c).
WaveFit power_law(const std::vector<std::array<double, 2>>& p_c);

// Exposed for the tests.
Envelope mohr_coulomb_envelope(const std::vector<std::array<double, 2>>& sigma_1_3_Pa);
// sin psi from increments of axial and volumetric strain (compressive positive).
double dilatancy_sin(double d_axial, double d_volumetric);

}  // namespace silo::element
