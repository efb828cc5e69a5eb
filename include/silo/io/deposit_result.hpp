#pragma once
// `silo deposit`'s run result (deposit_summary.json) from the deposition's
// packing and its back-propagated forces: the bulk measurements, the
// per-band profile with its references, the fit and the totals.

#include <cstdint>

#include "silo/deposit/depositor.hpp"
#include "silo/deposit/forces.hpp"
#include "silo/io/deposit_config.hpp"
#include "silo/io/run_result.hpp"
#include "silo/io/vtk.hpp"

namespace silo::io {

// Bands of one mean diameter below the packing's equivalent surface, whose
// bulk packing fraction (measured away from the walls, floor and top)
// gives gamma and EN 1991-4's h_c. t.run_s is the deposition's time.
RunResult deposit_result(const Config& c, const DepositSetup& setup, const deposit::Depositor& dep,
                         const deposit::ForceResult& f, std::uint64_t seed, const RunTimes& t);

// The grains for ParaView: radius_m, force_N (|load passed on|), supports.
PointCloud deposit_grains_cloud(const deposit::Packing& pk, const deposit::ForceResult& f);

}  // namespace silo::io
