#include "cli.hpp"

namespace silo::cli {

// The one table from command word to implementation. Adding a command means
// one row here and its run_* function.
const std::vector<Command>& commands() {
  static const std::vector<Command> table{
      {"janssen", "--config FILE [options]", "analytic references (Janssen, EN 1991-4)", run_janssen},
      {"ca", "--config FILE [options]", "one run of the hexagonal-lattice layer automaton", run_ca},
      {"ensemble", "--config FILE [options]", "N stochastic CA runs and their statistics", run_ensemble},
      {"dem", "--config FILE [options]", "DEM filling: settle grains in the silo, wall loads per band",
       run_dem},
      {"deposit", "--config FILE [options]", "sequential deposition + back-propagated forces", run_deposit},
      {"compare", "--config FILE [options]", "every model on one silo: one table, agreement with the DEM",
       run_compare},
      {"calibrate", "--config FILE [options]", "fit the lattice automaton to the DEM: calibration.ini",
       run_calibrate},
      {"check", "--config FILE", "validate the config and print the derived geometry", run_check},
  };
  return table;
}

}  // namespace silo::cli
