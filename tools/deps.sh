#!/usr/bin/env bash
# Installs the Debian packages silo needs, only those missing (idempotent;
# apt-get update runs only when something must be installed).
#   tools/deps.sh [PACKAGE...]   also the packages named (tools/mpi.sh: Open MPI)
set -euo pipefail
packages=(g++ cmake make libeigen3-dev libboost-program-options-dev libcgal-dev libgmp-dev libmpfr-dev
  nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev clang-format python3 python3-matplotlib
  clang libclang-rt-14-dev libomp-14-dev  # the last three: tools/fuzz.sh (libFuzzer, clang's OpenMP)
  "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "tools/deps.sh: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
