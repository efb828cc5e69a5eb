#!/usr/bin/env bash
# README command 2: install what is missing, then the whole test suite:
# format check, Release build + ctest, AddressSanitizer/UBSan build + ctest,
# kill -9 trials on the Release binary (tools/kill_trials.sh, 4 a command),
# then, where clang is present, the ThreadSanitizer stage (tools/tsan.sh: the
# ensemble's, the DEM's and the CLI's thread tests on 2 threads), each
# libFuzzer harness for 10 s (tools/fuzz.sh), and the MPI build's ensemble
# on 2 and 3 ranks against one process (tools/mpi.sh, which installs Open
# MPI). Under CI (CI=true) warnings are errors.
#   tools/test.sh                 every stage
#   tools/test.sh --only STAGE    one stage: format | release | asan | kill | tsan | fuzz | mpi
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
only=""
case "${1:-}" in
  "") ;;
  --only)
    only=${2:-}
    case "$only" in
      format | release | asan | kill | tsan | fuzz | mpi) ;;
      *) echo "tools/test.sh: --only takes format, release, asan, kill, tsan, fuzz or mpi (got '$only')" >&2; exit 2 ;;
    esac ;;
  *) echo "tools/test.sh: unknown argument '$1' (tools/test.sh [--only STAGE])" >&2; exit 2 ;;
esac
stage() { [ -z "$only" ] || [ "$only" = "$1" ]; }
"$root/tools/deps.sh"
werror=()
[ "${CI:-}" = "true" ] && werror=(-DSILO_WERROR=ON)

if stage format; then
  echo "== format check (clang-format --dry-run)"
  mapfile -t sources < <(cd "$root" && git ls-files '*.cpp' '*.hpp' 2>/dev/null || find src include tests tools -name '*.[ch]pp')
  (cd "$root" && clang-format --dry-run --Werror "${sources[@]}")
fi

jobs=$(nproc 2>/dev/null || echo 2)
for type in release asan; do
  stage "$type" || continue
  echo "== build $type"
  "$root/tools/build.sh" "$type" "${werror[@]}"
  echo "== ctest $type"
  (cd "$root/build/$type" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --output-on-failure -j "$jobs")
done
if stage kill; then
  echo "== faults: kill -9 at random moments (tools/kill_trials.sh 4)"
  stage release || "$root/tools/build.sh" release "${werror[@]}"
  "$root/tools/kill_trials.sh" 4
fi
# The clang stages: skipped without clang++, unless asked for by --only.
with_clang() {
  command -v clang++ >/dev/null && return 0
  [ -z "$only" ] && return 1
  echo "tools/test.sh: the $only stage needs clang++ (tools/deps.sh installs it)" >&2
  exit 2
}
if stage tsan && with_clang; then
  echo "== tsan (ThreadSanitizer, 2 threads)"
  start=$SECONDS
  "$root/tools/tsan.sh" "${werror[@]}"
  echo "tsan: clean in $((SECONDS - start)) s"
fi
if stage fuzz && with_clang; then
  echo "== fuzz (10 s a harness)"
  "$root/tools/fuzz.sh" 10
fi
if stage mpi; then
  echo "== mpi (silo ensemble on 2 and 3 ranks against one process)"
  "$root/tools/mpi.sh" "${werror[@]}"
fi
