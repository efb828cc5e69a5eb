#!/usr/bin/env bash
# Issue 17's speed figures for silo compare on one config (default
# configs/default.ini): the comparison without the DEM but with a
# calibration (target: 10 s), and the whole comparison with its DEM (target:
# 3 minutes on a 2-core machine). Prints each run's wall time and the models'
# own times from compare_summary.json.
# usage: tools/compare_timing.sh [CONFIG [CALIBRATION.ini]]   (SKIP_DEM=1: the first only)
#   CALIBRATION defaults to a fragment fitted by `silo calibrate` on the
#   config's own DEM, which the full run makes first.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
silo=${SILO:-$root/build/release/bin/silo}
config=${1:-$root/configs/default.ini}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
report() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
s = json.load(open(sys.argv[1] + "/compare_summary.json"))
print(f"{sys.argv[2]}: {s['elapsed_s']:.1f} s in silo, valid {s['valid']}, reference {s['reference_model']}")
for name, m in s["models"].items():
    print(f"  {name:<14} scale {m['scale']:.3g}  {m['seconds']:.2f} s")
PY
}
calibration=${2:-}
if [ -z "${SKIP_DEM:-}" ]; then
  start=$(date +%s%N)
  "$silo" compare --quiet --allow-unsettled --config "$config" --out "$tmp/full"
  echo "whole compare with the DEM: $(( ($(date +%s%N) - start) / 1000000 )) ms wall"
  report "$tmp/full" "with the DEM"
  [ -n "$calibration" ] || calibration=$tmp/full/calibrate/calibration.ini
fi
args=()
[ -n "$calibration" ] && [ -f "$calibration" ] && args=(--set compare.calibration="$calibration")
start=$(date +%s%N)
"$silo" compare --quiet --no-dem --config "$config" --out "$tmp/nodem" "${args[@]}"
echo "compare --no-dem${args:+ with a calibration}: $(( ($(date +%s%N) - start) / 1000000 )) ms wall"
report "$tmp/nodem" "without the DEM"
