#pragma once
// The one result of a model's run (DESIGN §8, issue 17): every model's
// command builds it in io from the model's plain results (io/ca_result.hpp,
// io/deposit_result.hpp, io/dem_result.hpp), writes its files from it, and
// `compare` composes the models from these fields alone, never from paths
// into a model's own summary.

#include <cmath>
#include <nlohmann/json.hpp>

#include "silo/common/layer_profile.hpp"
#include "silo/io/validity.hpp"
#include "silo/reference/janssen_fit.hpp"

namespace silo::io {

// Where the weight went, N (the DEM's: means over its averaging window).
// NaN where a model does not measure a total (an ensemble has no one weight).
struct RunTotals {
  double weight_N = std::nan("");
  double floor_N = std::nan("");
  double wall_vertical_N = std::nan("");
  double wall_normal_N = std::nan("");  // the DEM's only; the CA and the deposition measure p_h per layer
  double wall_fraction = std::nan("");  // wall_vertical_N / weight_N
  // (floor_N + wall_vertical_N) / weight_N - 1; for an ensemble the largest
  // |error| of its runs.
  double balance_error = std::nan("");
};

// A run's wall-clock times, s, as its summary reports them.
struct RunTimes {
  double elapsed_s = 0.0;  // the whole command so far: set-up, run and measurements
  double run_s = 0.0;      // the model's own stage (the automaton, the deposition, the DEM's steps)
  double cpu_s = 0.0;      // of the run, all threads (the DEM's; 0 where not measured)
};

struct RunResult {
  LayerProfile profile;  // <command>_layers.csv: the model's rows with the reference columns
  RunTotals totals;
  double packing_fraction = 0.0;  // the solid fraction the model's gamma = rho_s g phi takes
  double grain_diameter_m = 0.0;  // of the config the model ran on
  reference::JanssenFit fit;      // of p_h (the ensemble's mean), as in the summary's "fit"
  nlohmann::json counts;          // the summary's "counts" (sites, grains, contacts, steps ...)
  double seconds = 0.0;           // RunTimes::elapsed_s
  Validity validity;
  nlohmann::json summary;  // <command>_summary.json
};

struct ReferenceSetup;

// The Janssen fit of a profile's p_h over its rows; with `hopper_of`, the
// rows in that setup's hopper stay out (a hopper band's p_h is normal to the
// sloping facet, and Janssen's law is for the vertical walls).
reference::JanssenFit fit_p_h(const LayerProfile& profile, double mu_w, double hydraulic_radius_m,
                              const ReferenceSetup* hopper_of = nullptr);

}  // namespace silo::io
