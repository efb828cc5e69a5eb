#!/usr/bin/env bash
# The angle of repose of the DEM's heaps (configs/dem_heap_5k.ini) against
# grain friction mu and rolling resistance mu_r, three seeds each, and
# against the heap's size. Every run is one `silo dem` on one thread, two
# at a time; a run whose line is already in the results file is not run
# again, so a stopped study continues where it stopped.
#   tools/repose_study.sh table [GRAINS]   mu 0.3/0.5/0.7 x mu_r 0.1/0.3/0.5, seeds 1-3 (GRAINS default 5000)
#   tools/repose_study.sh size             mu 0.5, mu_r 0.3: 1,000, 5,000 (seeds 1-3) and 20,000 grains (seed 1)
# Runs two at a time on one thread each; THREADS=2 PARALLEL=1 gives a run
# both cores (the same bytes: the DEM does not depend on its thread count).
# Results: RESULTS (default out/repose_study.tsv), one line a run:
#   grains mu mu_r seed angle_deg r2 rings settled wall_s
# then the summary: the mean and sample standard deviation over the seeds
# whose heap settled (one that did not is counted, never averaged in).
# The box side and the inlet's height grow as grains^(1/3) from 0.36 m and
# 0.1 m at 5,000, the pour lasts
# grains / 1,500 s, and the stop test starts 0.5 s after it ends.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=${1:-}
silo=${SILO:-$root/build/release/bin/silo}
results=${RESULTS:-$root/out/repose_study.tsv}
[ -x "$silo" ] || { echo "$0: no $silo (tools/build.sh release)" >&2; exit 2; }
mkdir -p "$(dirname "$results")"
touch "$results"
jobs=()
case "$mode" in
  table)
    n=${2:-5000}
    for mu in 0.3 0.5 0.7; do for mur in 0.1 0.3 0.5; do for seed in 1 2 3; do
      jobs+=("$n $mu $mur $seed")
    done; done; done ;;
  size)
    for n in 1000 5000; do for seed in 1 2 3; do jobs+=("$n 0.5 0.3 $seed"); done; done
    jobs+=("20000 0.5 0.3 1") ;;
  *) echo "usage: $0 table [GRAINS] | size" >&2; exit 2 ;;
esac

one() {  # grains mu mu_r seed: appends one line to $results
  local n=$1 mu=$2 mur=$3 seed=$4
  grep -q "^$n $mu $mur $seed " "$results" && return 0
  local side inlet settle maxt dir
  side=$(/usr/bin/python3 -c "print(round(0.36 * ($n / 5000) ** (1 / 3), 4))")
  # the inlet rises with the heap (apex 0.07 m at 5,000 grains) so that the
  # pour never buries it
  inlet=$(/usr/bin/python3 -c "print(round(0.1 * ($n / 5000) ** (1 / 3), 4))")
  settle=$(/usr/bin/python3 -c "print(round($n / 1500 + 0.5, 3))")
  maxt=$(/usr/bin/python3 -c "print(round($n / 1500 + 4, 3))")
  dir=$(mktemp -d)
  local t0=$SECONDS
  "$silo" dem --config "$root/configs/dem_heap_5k.ini" --threads "$threads" --seed "$seed" -q --out "$dir" \
    --set dem.grains="$n" --set silo.side="$side" --set dem.insert_height="$inlet" --set dem.friction="$mu" --set dem.rolling_friction="$mur" \
    --set dem.settle_time="$settle" --set dem.max_time="$maxt" > /dev/null 2>&1 || true
  local wall=$((SECONDS - t0))
  /usr/bin/python3 - "$dir/dem_summary.json" "$n $mu $mur $seed" "$wall" >> "$results" <<'PY'
import json, sys
try:
    s = json.load(open(sys.argv[1]))
except OSError:  # killed or refused: no line, so that a resumed study runs it again
    sys.exit()
r = s.get("repose", {})
settled = "yes" if s.get("stop", {}).get("reason") == "settled" else "no"
print(sys.argv[2], f"{r.get('angle_deg', float('nan')):.2f} {r.get('r2', float('nan')):.3f} {r.get('rings', 0)}",
      settled, sys.argv[3])
PY
  rm -rf "$dir"
}
export -f one
threads=${THREADS:-1}
export silo results root threads
printf '%s\n' "${jobs[@]}" | xargs -P "${PARALLEL:-2}" -L 1 bash -c 'one $0 $1 $2 $3'

/usr/bin/python3 - "$results" <<'PY'
import collections, math, sys
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    n, mu, mur, seed, angle, r2, rings, settled, wall = line.split()
    runs[(int(n), mu, mur)].append((float(angle), settled == "yes", float(wall)))
print("grains  mu   mu_r  angle (deg), settled runs   settled/runs  wall s")
for (n, mu, mur), v in sorted(runs.items()):
    # a heap that did not settle is no result: the angle is of the settled runs only
    a = [x[0] for x in v if x[1] and not math.isnan(x[0])]
    wall = sum(x[2] for x in v) / len(v)
    if not a:
        print(f"{n:6d}  {mu:4} {mur:4}  not settled                  0/{len(v)}      {wall:6.0f}")
        continue
    mean = sum(a) / len(a)
    # sample standard deviation by hand: statistics.stdev fails on some
    # float inputs in Debian 12's Python 3.11
    sd = math.sqrt(sum((x - mean) ** 2 for x in a) / (len(a) - 1)) if len(a) > 1 else 0.0
    print(f"{n:6d}  {mu:4} {mur:4}  {mean:5.1f} +- {sd:4.1f}                {len(a)}/{len(v)}      {wall:6.0f}")
PY
