#pragma once
// The lattice automaton calibrated against a reference wall-load profile
// (issue 17; docs/calibration.md). The CA on a rough wall of grains cannot
// carry the DEM's wall friction (its wall contacts point 35 deg off the
// vertical, so p_w/p_h >= sqrt 2), so the calibrated CA takes the smooth wall
// and the `random` rule, and fits the seven parameters that have no measured
// counterpart in the lattice:
//   - the lattice's friction angle (ca.friction_angle), which sets how far a
//     load leans off the vertical and so the deep K = p_h/p_v;
//   - the smooth wall's friction angle (ca.wall_friction_angle): p_w/p_h;
//   - the depth over which the wall friction is mobilised
//     (ca.wall_mobilisation, in A/U), and the fraction mobilised at the
//     surface (ca.wall_mobilisation_surface; below 0 the wall holds the
//     top down, as after a fast fill that springs back);
//   - the in-layer contacts' lateral ratio (ca.lateral_ratio) below a depth
//     (ca.lateral_depth, A/U) and at the surface (ca.lateral_ratio_surface),
//     linear between: K where the loads have not yet leant, and the top a
//     rain's impact compacted.
// A grid and a compass search from its best points fit the first four
// deterministically; at each point the lateral three are solved exactly
// (fit_lateral: p_h is affine in lambda). The profile, not each knob, is
// what the fit determines (docs/calibration.md).
//
// Misfit of a model profile against the target, per quantity q = p_h, p_w:
//   e_q = sqrt(mean_bands (q_model(z) - q_target(z))^2) / max_bands q_target,
// the model interpolated linearly at the target's band depths (bands beyond
// the model's deepest layer are left out, and counted); combined, what the
// fit minimises, e = ((e_h^4 + e_w^4) / 2)^(1/4): each is bounded by its
// target (10 % on the fitted silo), so the larger weighs most.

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
  double lateral_ratio_surface = 0.0;      // ca.lateral_ratio_surface: lambda at z = 0 (with a ramp)
  double lateral_depth_R = 0.0;            // ca.lateral_depth: the ramp's depth, in A/U (0: none)
};

// The search box; the smooth wall also needs wall <= friction (a wall
// rougher than the solid would shear the solid).
struct Bounds {
  double friction_lo_deg = 2.0, friction_hi_deg = 54.5;  // below 54.74 (io/ca_config.cpp)
  double wall_lo_deg = 0.0, wall_hi_deg = 60.0;
  // 0 (no in-layer stress, the seed's automaton) is a physical bound, not
  // an edge of the search: an optimum there is determined.
  double lateral_lo = 0.0, lateral_hi = 1.2;
  // The deepest ramp of the lateral ratio tried (A/U; the ramps run in
  // steps of 0.5 down to the deepest band); 0: a uniform ratio only.
  double lateral_depth_hi_R = 1e9;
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
  // Runs of the ensembles that rank the grid's points (0, or >= runs: the
  // full ensemble everywhere). The compass, from the best three, runs the
  // full ensemble: the grid only has to find the basin.
  int screen_runs = 0;
  std::uint64_t seed0 = 1;
  int threads = 1;
};

// The ensemble-mean wall profile of the model with the given knobs.
WallProfile run_model(const CaModel& model, const Knobs& knobs);

struct Evaluation {
  Knobs knobs;
  Misfit misfit;
  bool screened = false;  // by the screening ensemble (CaModel::screen_runs)
};

struct Calibration {
  Knobs knobs;
  Misfit misfit;
  std::vector<Evaluation> trace;  // every evaluation, in order
  bool at_bound = false;          // the optimum lies on the search box's edge: widen it or distrust it
  double step_deg = 0.0;          // the compass step at the end (the knobs' resolution)
};

// Grid of 6 x 7 x 3 x 3 points over the box (friction, wall friction, wall
// mobilisation depth and surface fraction), ranked by CaModel::screen_runs,
// then a compass search from each of the three best grid points with steps
// halved down to `resolution_deg` (the mobilisation depth steps 1/5 of the
// degrees', the surface fraction 1/20); the best end wins. The lateral
// knobs are solved at every point. Deterministic: the same inputs give the
// same knobs. The misfit returned is of run_model at the knobs.
Calibration calibrate(const CaModel& model, const WallProfile& target, const Bounds& bounds = {},
                      double resolution_deg = 0.05);

// The same search over any evaluator (for tests and other models): given
// the angles and the mobilisation, it returns the misfit and the lateral
// knobs it chose. With a `screen`, the grid is ranked by it and the rest
// evaluated by `evaluate`; each distinct point is evaluated once by each.
using Evaluator = std::function<Evaluation(const Knobs&)>;
Calibration calibrate(const Evaluator& evaluate, const Bounds& bounds, double resolution_deg,
                      const Evaluator& screen = {});

// The lateral knobs of one point, solved: `without` is the point's profile
// with lambda = 0 and g its p_h per unit lambda at the same rows
// (ca::EnsembleResult::lateral_unit_Pa); the target's p_h is fitted by
// lambda(z) over [lateral_lo, lateral_hi] (R_m = A/U, m).
Evaluation fit_lateral(const WallProfile& target, const WallProfile& without, const std::vector<double>& g,
                       const Knobs& at, const Bounds& bounds, double R_m);

}  // namespace silo::calibrate
