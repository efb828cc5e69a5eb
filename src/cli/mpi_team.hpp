#pragma once
// The MPI ranks of a `silo` process. Built with -DSILO_MPI=ON, `mpirun -np P
// silo ensemble ...` shares the ensemble's runs over the ranks
// (ca::EnsembleTeam); rank 0 alone merges, prints and writes. Without MPI, or
// outside mpirun, there is one rank and every function here is trivial.

#include "silo/ca/ensemble.hpp"

namespace silo::cli {

// MPI_Init on construction and MPI_Finalize on destruction (nothing without
// SILO_MPI): one per process, in main.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

int mpi_rank();   // 0 without MPI
int mpi_ranks();  // 1 without MPI
// Ends every rank with exit status `code` (MPI_Abort): a rank that fails
// alone would otherwise leave the others waiting in a collective forever.
[[noreturn]] void mpi_abort(int code);
// The team of this process's ranks: gather through MPI_Gatherv to rank 0.
ca::EnsembleTeam mpi_team();

}  // namespace silo::cli
