#!/usr/bin/env bash
# tools/tsan.sh [cmake args...]: the ThreadSanitizer stage of tools/test.sh
# (docs/reliability.md, "Threads"). Configures build/tsan with clang
# (RelWithDebInfo, -DSILO_TSAN=ON: every module and test built with
# -fsanitize=thread, OpenMP from LLVM's libomp, no benchmarks, no fuzzing),
# builds only silo and the three test programs that run threads (test_ca,
# test_dem, test_cli_threads), and runs on 2 OpenMP threads:
#   * the ensemble's tests (test_ca, Ensemble.*), on 1 to 3 threads;
#   * the DEM's tests that run on the team (test_dem: the engine's and the
#     polydisperse run's thread-count tests, parallel_min = 1); the others
#     stay below the 512 grains of a parallel loop, or set one thread;
#   * test_cli_threads: ensemble, dem, compare and calibrate through the
#     binary with --threads 1, 2 and 3.
# libomp loads Archer (libarcher.so), which tells TSan about OpenMP's
# barriers, reductions and task ends; the stage checks that it announced
# itself. TSAN_OPTIONS: halt_on_error=1 (the first race ends the program,
# exit 66, and fails its test), ignore_noninstrumented_modules=1 (Archer's
# advice: libomp and the system libraries are not instrumented, and their
# internals would be reported). No suppressions.
# Exit status: 0 clean, 1 a test failed or raced, 2 no clang.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build/tsan"
command -v clang++ >/dev/null || { echo "tools/tsan.sh: clang++ not found (tools/deps.sh installs it)" >&2; exit 2; }
jobs=$(nproc 2>/dev/null || echo 2)
((jobs > 2)) && jobs=2  # each test runs 2 threads

cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSILO_TSAN=ON \
  -DSILO_BUILD_BENCHMARKS=OFF -DSILO_FUZZ=OFF "$@" >/dev/null
cmake --build "$build" -j "$jobs" --target silo test_ca test_dem test_cli_threads

export OMP_NUM_THREADS=2
export TSAN_OPTIONS="halt_on_error=1 ignore_noninstrumented_modules=1"
cd "$build"
# Archer is active: it says so when the program's first team starts.
ARCHER_OPTIONS=verbose=1 tests/ca/test_ca --gtest_filter=Ensemble.BitIdenticalForAnyThreadCount >archer.log 2>&1 ||
  { cat archer.log; exit 1; }
grep -q "Archer detected OpenMP application with TSan" archer.log ||
  { cat archer.log; echo "tools/tsan.sh: libomp did not load Archer: TSan cannot see OpenMP's synchronisation" >&2; exit 1; }
status=0
ctest --output-on-failure -L '^test_ca$' -R '^Ensemble\.' || status=1
ctest --output-on-failure -L '^test_dem$' \
  -R '^(Engine\.DeterministicRunToRunAndAcrossThreadCounts|Polydisperse\.BitIdenticalAcrossThreadCounts)$' || status=1
ctest --output-on-failure -L '^test_cli_threads$' || status=1
exit "$status"
