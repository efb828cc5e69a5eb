#pragma once
// Memory bounds (issue 20): every command estimates what a model will
// allocate from the config alone, before it allocates, and refuses (an
// InputError, exit status 2) where the estimate exceeds the memory this
// process may use or --max-memory. The estimates are the models' own arrays
// counted from their element sizes: lattice sites per layer for the
// automaton, grains and neighbour-list entries for the DEM and the
// deposition; tools/memory_check.sh sets them beside the measured peak RSS
// (docs/reliability.md). They aim a little high: a refusal costs a rerun, an
// out-of-memory kill costs the run.

#include <optional>
#include <string>

#include "silo/dem/params.hpp"
#include "silo/io/ca_config.hpp"
#include "silo/io/config.hpp"
#include "silo/io/deposit_config.hpp"

namespace silo::io {

struct Footprint {
  std::string model;   // "the lattice automaton"
  double bytes = 0.0;  // estimated peak of the model's arrays
  std::string detail;  // what the estimate counts: "2 layers x 1.3e6 sites x 60 B + ..."
  std::string remedy;  // the keys that change it, with their values and origins
};

// The memory the estimate is held against: the smaller of the machine's
// available memory (MemAvailable), the cgroup's limit less its use, the
// address-space limit (ulimit -v) less the process's size, and --max-memory.
struct MemoryLimit {
  double bytes = 0.0;
  std::string source;  // "available memory (/proc/meminfo MemAvailable)", "--max-memory 2 GiB"
};
MemoryLimit memory_limit(std::optional<double> max_memory_bytes);

// "2GiB", "512 MiB", "1.5G", "3e9" (bytes): K/M/G/T and KiB/MiB/GiB/TiB are
// powers of 1024, kB/MB/GB/TB of 1000. Throws InputError naming `origin`.
double parse_memory_size(const std::string& text, const std::string& origin);
std::string format_bytes(double bytes);  // "9.3 GiB"

// Throws InputError naming the estimate, its parts, the limit and the remedy
// when f.bytes > limit.bytes.
void require_memory(const Footprint& f, const MemoryLimit& limit);

// One automaton run (ensemble = nullptr) or an ensemble of `threads` workers.
Footprint ca_footprint(const Config& c, const CaSetup& s, const EnsembleSetup* ensemble, int threads);
Footprint deposit_footprint(const Config& c, const DepositSetup& s);
// The force stage writes each list entry once: no per-thread copies, so no
// thread count.
Footprint dem_footprint(const Config& c, const dem::DemParams& p);

}  // namespace silo::io
