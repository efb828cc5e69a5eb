#pragma once
// One whole run of a model, as its own command makes it, for the commands
// that compose models (calibrate, compare) as well as the model's command
// itself: runs the model on the given config, writes every file of the
// command into opts.out_dir, and returns what they hold. opts.command names
// the files (<command>_layers.csv ...).

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "silo/common/layer_profile.hpp"
#include "silo/io/validity.hpp"

namespace silo::cli {

struct ModelRun {
  LayerProfile profile;    // <command>_layers.csv: the profile with its references
  nlohmann::json summary;  // <command>_summary.json
  io::Validity validity;
};

ModelRun run_ca_files(const CommonOptions& opts, const io::Config& c);
ModelRun run_ensemble_files(const CommonOptions& opts, const io::Config& c);
ModelRun run_deposit_files(const CommonOptions& opts, const io::Config& c);
// silo dem's fill (resuming if opts.resume).
ModelRun run_dem_files(const CommonOptions& opts, const io::Config& c);
// silo calibrate: calibration.json, and calibration.ini if the fit is valid.
io::Validity calibrate_files(const CommonOptions& opts, const io::Config& c);

}  // namespace silo::cli
