#!/usr/bin/env bash
# The MPI stage of tools/test.sh: installs Open MPI if missing, builds silo
# with -DSILO_MPI=ON into build/mpi (the binary only) and runs its ctest,
# which compares `mpirun -np 2|3 silo ensemble` with a single process byte
# for byte (tests/cli/mpi_ensemble.sh). Ordinary builds do not need MPI.
#   tools/mpi.sh [cmake args...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
packages=(libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "tools/mpi.sh: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S "$root" -B "$root/build/mpi" -DCMAKE_BUILD_TYPE=Release -DSILO_MPI=ON -DSILO_BUILD_TESTS=OFF \
  -DSILO_BUILD_BENCHMARKS=OFF "$@" >/dev/null
cmake --build "$root/build/mpi" -j "$jobs" --target silo
(cd "$root/build/mpi" && ctest --output-on-failure)
