#!/usr/bin/env bash
# The MPI stage of tools/test.sh: installs Open MPI if missing, builds silo
# with -DSILO_MPI=ON into build/mpi (the binary only) and runs its ctest,
# which compares `mpirun -np 2|3 silo ensemble` with a single process byte
# for byte (tests/cli/mpi_ensemble.sh). Ordinary builds do not need MPI.
#   tools/mpi.sh [cmake args...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/deps.sh" libopenmpi-dev openmpi-bin
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S "$root" -B "$root/build/mpi" -DCMAKE_BUILD_TYPE=Release -DSILO_MPI=ON -DSILO_BUILD_TESTS=OFF \
  -DSILO_BUILD_BENCHMARKS=OFF "$@" >/dev/null
cmake --build "$root/build/mpi" -j "$jobs" --target silo
(cd "$root/build/mpi" && ctest --output-on-failure)
