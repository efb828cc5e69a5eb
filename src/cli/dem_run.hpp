#pragma once
// One whole `silo dem` run, for the commands that need a DEM reference
// (calibrate, compare) as well as `silo dem` itself: runs the fill of the
// config (resuming if opts.resume), writes every dem_* file into
// opts.out_dir and returns what they hold.

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "silo/common/layer_profile.hpp"
#include "silo/io/validity.hpp"
#include "silo/reference/janssen_fit.hpp"

namespace silo::cli {

struct DemRun {
  LayerProfile profile;    // dem_layers.csv: the bands with their references
  nlohmann::json summary;  // dem_summary.json
  io::Validity validity;
  reference::JanssenFit fit;  // of the vertical wall's p_h
};

DemRun run_dem_files(const CommonOptions& opts, const io::Config& c);

}  // namespace silo::cli
