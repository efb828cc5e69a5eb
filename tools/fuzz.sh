#!/usr/bin/env bash
# tools/fuzz.sh [SECONDS] [HARNESS...]: builds the libFuzzer harnesses of
# tests/fuzz with clang (build/fuzz: ASan + UBSan + libFuzzer) and runs each
# for SECONDS (default 60), one after the other, printing its executions.
# Harnesses: ini set vertices radii (default all). The seeds
# (tests/fuzz/corpus/H) and the regression inputs (tests/fuzz/regression/H)
# start each run; what a run adds stays in build/fuzz/corpus/H; an input that
# fails is written to build/fuzz/artifacts/H/ (add it to the regression
# directory once the bug is fixed). Exit status 1 if any harness failed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
harnesses=("$@")
((${#harnesses[@]})) || harnesses=(ini set vertices radii)
build="$root/build/fuzz"
command -v clang++ >/dev/null || { echo "tools/fuzz.sh: clang++ not found (tools/deps.sh installs it)" >&2; exit 2; }

cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSILO_SANITIZE=ON \
  -DSILO_FUZZ=ON -DSILO_BUILD_TESTS=OFF -DSILO_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target "${harnesses[@]/#/fuzz_}"

# A dictionary of the config's words (every key, its section, "key = "), from
# the one table of keys.
dict="$build/config.dict"
grep -o '{"[a-z_]*\.[a-zA-Z_0-9]*"' "$root/src/io/config_keys.cpp" | tr -d '{"' | sort -u |
  awk -F. '{ printf "\"%s\"\n\"[%s]\"\n\"%s = \"\n", $0, $1, $2 }' | sort -u >"$dict"

failed=()
for h in "${harnesses[@]}"; do
  mkdir -p "$build/corpus/$h" "$build/artifacts/$h"
  log="$build/fuzz_$h.log"
  dict_opt=()
  [[ $h == ini || $h == set ]] && dict_opt=(-dict="$dict")
  status=0
  start=$SECONDS
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 "$build/tests/fuzz/fuzz_$h" -max_total_time="$seconds" \
    -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$build/artifacts/$h/" "${dict_opt[@]}" \
    "$build/corpus/$h" "$root/tests/fuzz/corpus/$h" "$root/tests/fuzz/regression/$h" >"$log" 2>&1 || status=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  echo "fuzz $h: ${execs:-?} executions in $((SECONDS - start)) s$( ((status)) && echo ", FAILED (exit $status, $log)")"
  ((status)) && failed+=("$h")
done
if ((${#failed[@]})); then
  echo "tools/fuzz.sh: failed: ${failed[*]} (inputs in $build/artifacts/)" >&2
  exit 1
fi
