#pragma once
// One whole run of a model, as its own command makes it, for the commands
// that compose models (calibrate, compare) as well as the model's command
// itself: runs the model on the given config, writes every file of the
// command into opts.out_dir, and returns its run result (io/run_result.hpp).
// opts.command names the files (<command>_layers.csv ...).

#include "cli.hpp"
#include "silo/dem/filling.hpp"
#include "silo/io/run_result.hpp"
#include "silo/io/validity.hpp"

namespace silo::cli {

io::RunResult run_ca_files(const CommonOptions& opts, const io::Config& c);
io::RunResult run_ensemble_files(const CommonOptions& opts, const io::Config& c);
io::RunResult run_deposit_files(const CommonOptions& opts, const io::Config& c);
// The [dem] keys with --seed, and the engine silo dem builds from them
// (its InputError given the key's origin): for silo dem and for the
// LIGGGHTS deck and import, which must see the same DEM.
dem::DemParams dem_params(const CommonOptions& opts, const io::Config& c);
dem::SiloEngine dem_engine(const io::Config& c, const dem::DemParams& p);
// silo dem's fill (resuming if opts.resume).
io::RunResult run_dem_files(const CommonOptions& opts, const io::Config& c);
// Whether `dir` holds a checkpoint of silo dem (what --resume continues from).
bool has_dem_checkpoint(const std::filesystem::path& dir);
// silo calibrate: calibration.json, and calibration.ini if the fit is valid.
io::Validity calibrate_files(const CommonOptions& opts, const io::Config& c);

}  // namespace silo::cli
