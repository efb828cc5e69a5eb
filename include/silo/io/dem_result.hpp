#pragma once
// `silo dem`'s run result (dem_summary.json) from the engine and its fill's
// result: the band profile with its references, the fit of the vertical
// walls' p_h, the totals over the averaging window and the reasons a
// finished fill is not a result (issue 16).

#include <cstdint>
#include <string>

#include "silo/dem/filling.hpp"
#include "silo/dem/params.hpp"
#include "silo/io/checkpoint.hpp"
#include "silo/io/config.hpp"
#include "silo/io/run_result.hpp"

namespace silo::io {

// What the command knew of its run besides the engine and the fill's state:
// its seed, where it started, and what its observers recorded.
struct DemRunLog {
  std::uint64_t seed = 1;
  std::uint64_t first_step = 0;        // the engine's step when this process started (a resume's)
  std::string resumed_from;            // the checkpoint it resumed from; empty for a fresh run
  std::vector<ConfigChange> extended;  // keys the resume changed where they cannot change the past
  std::uint64_t checkpoints = 0;       // written by this process
  std::size_t vtk_frames = 0;
  double energy_inserted_J = 0.0;  // the energy log's last row
  double energy_error_J = 0.0;
  int threads = 1;
  RunTimes times;  // run_s and cpu_s of the steps in this process
};

// The part of a DEM result that the band sums give, for `silo dem` and
// `silo import liggghts` alike: the profile with its references, the fit of
// p_h, the totals; the summary's header (`command`), "totals", "packing",
// "fit" and "counts" (bands, samples). Its validity is empty.
RunResult dem_band_result(const Config& c, const dem::DemParams& p, const dem::BandLayout& layout,
                          const dem::BandSums& sums, const std::string& command);
// A settled bed's wall and floor forces carry its weight to 2 %: a larger
// (or no) balance is a reason the result is not valid.
void add_balance_reason(Validity& v, double balance_error);

// The summary's "dem": the law, its constants, the grain sizes, dt and the
// contact time silo dem ran with.
nlohmann::json dem_params_json(const Config& c, const dem::DemParams& p, const dem::SiloEngine& built);

RunResult dem_result(const Config& c, const dem::DemParams& p, const dem::SiloEngine& built,
                     const dem::FillResult& r, const DemRunLog& log);

}  // namespace silo::io
