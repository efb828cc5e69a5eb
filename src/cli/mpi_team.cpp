#include "mpi_team.hpp"

#include <cstdint>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <vector>

#ifdef SILO_MPI
#include <mpi.h>
#endif

namespace silo::cli {

#ifdef SILO_MPI

MpiSession::MpiSession(int& argc, char**& argv) { MPI_Init(&argc, &argv); }
MpiSession::~MpiSession() { MPI_Finalize(); }

int mpi_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int mpi_ranks() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

void mpi_abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);  // MPI_Abort does not return; this keeps [[noreturn]] honest
}

namespace {

// Every rank's bytes, concatenated in rank order, on rank 0 (empty elsewhere).
// MPI counts bytes in an int: a round's runs must fit 2 GiB.
void require_int_count(std::int64_t bytes) {
  if (bytes > INT32_MAX)
    throw std::runtime_error("ensemble: one round of runs exceeds MPI's 2 GiB message; use fewer threads");
}

std::vector<char> gather_to_root(const std::vector<char>& mine) {
  const int ranks = mpi_ranks(), rank = mpi_rank();
  require_int_count(static_cast<std::int64_t>(mine.size()));
  const int count = static_cast<int>(mine.size());
  std::vector<int> counts(rank == 0 ? static_cast<std::size_t>(ranks) : 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> displs(counts.size(), 0);
  std::vector<char> all;
  if (rank == 0) {
    const std::int64_t total = std::accumulate(counts.begin(), counts.end(), std::int64_t{0});
    require_int_count(total);
    for (std::size_t r = 1; r < counts.size(); ++r) displs[r] = displs[r - 1] + counts[r - 1];
    all.resize(static_cast<std::size_t>(total));
  }
  MPI_Gatherv(mine.data(), count, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE, 0,
              MPI_COMM_WORLD);
  return all;
}

}  // namespace

ca::EnsembleTeam mpi_team() { return {mpi_rank(), mpi_ranks(), gather_to_root}; }

#else

MpiSession::MpiSession(int&, char**&) {}
MpiSession::~MpiSession() = default;
int mpi_rank() { return 0; }
int mpi_ranks() { return 1; }
void mpi_abort(int code) { std::exit(code); }
ca::EnsembleTeam mpi_team() { return {}; }

#endif

}  // namespace silo::cli
