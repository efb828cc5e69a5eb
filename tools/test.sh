#!/usr/bin/env bash
# README command 2: install what is missing, then the whole test suite:
# format check, Release build + ctest, AddressSanitizer/UBSan build + ctest,
# kill -9 trials on the Release binary (tools/kill_trials.sh, 4 a command),
# then each libFuzzer harness for 10 s (tools/fuzz.sh) where clang is present.
# Under CI (CI=true) warnings are errors.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/deps.sh"
werror=()
[ "${CI:-}" = "true" ] && werror=(-DSILO_WERROR=ON)

echo "== format check (clang-format --dry-run)"
mapfile -t sources < <(cd "$root" && git ls-files '*.cpp' '*.hpp' 2>/dev/null || find src include tests tools -name '*.[ch]pp')
(cd "$root" && clang-format --dry-run --Werror "${sources[@]}")

jobs=$(nproc 2>/dev/null || echo 2)
for type in release asan; do
  echo "== build $type"
  "$root/tools/build.sh" "$type" "${werror[@]}"
  echo "== ctest $type"
  (cd "$root/build/$type" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --output-on-failure -j "$jobs")
done
echo "== faults: kill -9 at random moments"
"$root/tools/kill_trials.sh" 4
if command -v clang++ >/dev/null; then
  echo "== fuzz (10 s a harness)"
  "$root/tools/fuzz.sh" 10
fi
