#pragma once
// The lattice automaton calibrated against a reference wall-load profile
// (issue 17; docs/calibration.md). The CA on a rough wall of grains cannot
// carry the DEM's wall friction (its wall contacts point 35 deg off the
// vertical, so p_w/p_h >= sqrt 2), so the calibrated CA takes the smooth wall
// and the `random` rule, and fits the five parameters that have no measured
// counterpart in the lattice:
//   - the lattice's friction angle (ca.friction_angle), which sets how far a
//     load leans off the vertical and so the deep K = p_h/p_v;
//   - the smooth wall's friction angle (ca.wall_friction_angle): p_w/p_h;
//   - the in-layer contacts' lateral ratio (ca.lateral_ratio): K near the
//     surface, where the loads have not yet leant;
//   - the depth over which the wall friction is mobilised
//     (ca.wall_mobilisation, in A/U), and the fraction mobilised at the
//     surface (ca.wall_mobilisation_surface; below 0 the wall holds the
//     top down, as after a fast fill that springs back).
// A grid and a compass search from its best points fit them
// deterministically; the profile, not each knob, is what the fit
// determines (docs/calibration.md).
//
// Misfit of a model profile against the target, per quantity q = p_h, p_w:
//   e_q = sqrt(mean_bands (q_model(z) - q_target(z))^2) / max_bands q_target,
// the model interpolated linearly at the target's band depths (bands beyond
// the model's deepest layer are left out, and counted); combined
// e = sqrt((e_h^2 + e_w^2) / 2).

#include <cstdint>
#include <functional>
#include <vector>

#include "silo/ca/automaton.hpp"
#include "silo/ca/lattice.hpp"
#include "silo/geometry/silo_section.hpp"

namespace silo::calibrate {

// Wall loads against depth below the equivalent surface (m, Pa).
struct WallProfile {
  std::vector<double> z_m, p_h_Pa, p_w_Pa;
  bool physical = true;  // false: the model's loads ran away (CaCounters::unphysical_layers); no fit
};

struct Misfit {
  double p_h = 0.0, p_w = 0.0, combined = 0.0;
  int bands = 0;  // target bands compared
};
Misfit misfit(const WallProfile& target, const WallProfile& model);

struct Knobs {
  double friction_angle_deg = 0.0;
  double wall_friction_angle_deg = 0.0;
  double lateral_ratio = 0.0;              // ca.lateral_ratio: the in-layer contacts' sigma_h / sigma_v
  double wall_mobilisation_R = 0.0;        // ca.wall_mobilisation: depth of full wall friction, in A/U
  double wall_mobilisation_surface = 0.0;  // ca.wall_mobilisation_surface: fraction mobilised at z = 0
};

// The search box; the smooth wall also needs wall <= friction (a wall
// rougher than the solid would shear the solid).
struct Bounds {
  double friction_lo_deg = 2.0, friction_hi_deg = 54.5;  // below 54.74 (io/ca_config.cpp)
  double wall_lo_deg = 0.0, wall_hi_deg = 60.0;
  // 0 (no in-layer stress, the seed's automaton) is a physical bound, not
  // an edge of the search: an optimum there is determined.
  double lateral_lo = 0.0, lateral_hi = 1.2;
  double mobilisation_lo_R = 0.0, mobilisation_hi_R = 12.0;  // likewise: 0 is the full friction everywhere
  double surface_lo = -1.0, surface_hi = 1.0;                // both physical bounds
};

// The automaton to calibrate: section, lattice options (wall = smooth is
// set by the calibration) and parameters (rule = random, layers, grain
// weight already scaled to the carried packing), and the ensemble whose mean
// profile is fitted.
struct CaModel {
  const geometry::SiloSection* section = nullptr;
  ca::LatticeOptions lattice;
  ca::CaParams params;
  int runs = 32;
  std::uint64_t seed0 = 1;
  int threads = 1;
};

// The ensemble-mean wall profile of the model with the given knobs.
WallProfile run_model(const CaModel& model, const Knobs& knobs);

struct Evaluation {
  Knobs knobs;
  Misfit misfit;
};

struct Calibration {
  Knobs knobs;
  Misfit misfit;
  std::vector<Evaluation> trace;  // every evaluation, in order
  bool at_bound = false;          // the optimum lies on the search box's edge: widen it or distrust it
  double step_deg = 0.0;          // the compass step at the end (the knobs' resolution)
};

// Grid of 6 x 7 x 3 x 3 x 3 points over the box (friction, wall friction,
// lateral ratio, wall mobilisation depth and surface fraction), then a
// compass search from each of the three best grid points with steps halved
// down to `resolution_deg` (the lateral ratio steps 1/50 of the degrees',
// the mobilisation depth 1/5, the surface fraction 1/20);
// the best end wins. Deterministic: the same inputs give the same knobs.
Calibration calibrate(const CaModel& model, const WallProfile& target, const Bounds& bounds = {},
                      double resolution_deg = 0.05);

// The same search over any evaluator (for tests and other models).
Calibration calibrate(const std::function<Misfit(const Knobs&)>& evaluate, const Bounds& bounds,
                      double resolution_deg);

}  // namespace silo::calibrate
