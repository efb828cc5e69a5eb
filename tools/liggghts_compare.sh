#!/usr/bin/env bash
# Paired benchmark of issue 5: LIGGGHTS-PUBLIC 3.8.0 (Debian's `liggghts`)
# against `silo dem` on one scenario with the same physics: the Goda & Ebert
# flat-bottomed square silo (side 27 d, height 85 d, d = 6 mm, rho = 1150),
# 625 * NLAYERS grains on a simple-cubic lattice (spacing 1.08 d) under the rim,
# Hooke with tangential history, e = 0.5, mu = 0.5, dt = 1e-5 s, 4 * SEGSTEPS
# steps. Deck: shared/peers/liggghts/in.silo_fill (its README gives the law).
#
# Reports each code's grain-steps/s on 1 and 2 cores (LIGGGHTS: mpirun -np 2;
# silo: --threads 2), the ratio, and both wall-pressure profiles per 2 d band.
#
# usage: tools/liggghts_compare.sh [NLAYERS=32] [SEGSTEPS=20000] [OUT=out/liggghts_compare]
#   env: SILO=path/to/silo  DECK=path/to/in.silo_fill  CORES="1 2"
#        REPORT_ONLY=1: no runs, only the report from what OUT already holds
#        (log.npN and dump.final_npN from LIGGGHTS, silo_tN/ from silo)
set -euo pipefail

NLAYERS=${1:-32}
SEGSTEPS=${2:-20000}
OUT=${3:-out/liggghts_compare}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SILO=${SILO:-$ROOT/build/release/bin/silo}
DECK=${DECK:-/work/shared/peers/liggghts/in.silo_fill}
CORES=${CORES:-"1 2"}

if ! command -v liggghts >/dev/null; then
  echo "installing Debian's liggghts ..." >&2
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq liggghts openmpi-bin >/dev/null
fi
[ -x "$SILO" ] || { echo "no silo binary at $SILO (set SILO=...)" >&2; exit 2; }
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
N=$((625 * NLAYERS))
NSTEPS=$((4 * SEGSTEPS))
T_END=$(python3 -c "print($NSTEPS * 1e-5)")
T_STOP=$(python3 -c "print(max($NSTEPS * 1e-5 - 0.02, 1e-5))")

for np in $CORES; do
  [ -n "${REPORT_ONLY:-}" ] && break
  echo "LIGGGHTS on $np core(s): $N grains, $NSTEPS steps" >&2
  (cd "$OUT" && if [ "$np" = 1 ]; then
      liggghts -in "$DECK" -var NLAYERS "$NLAYERS" -var NSEG 4 -var SEGSTEPS "$SEGSTEPS" -var TAG "np$np" \
        -var THERMO 2000 -log "log.np$np" >/dev/null
    else
      mpirun --allow-run-as-root --oversubscribe -np "$np" liggghts -in "$DECK" -var NLAYERS "$NLAYERS" -var NSEG 4 \
        -var SEGSTEPS "$SEGSTEPS" -var TAG "np$np" -var THERMO 2000 -log "log.np$np" >/dev/null
    fi)
  echo "silo on $np thread(s)" >&2
  # The same physics and step count: no early stop (settle_time = max_time),
  # the last 0.02 s averaged; a bed still moving then is marked invalid in
  # its files, and --allow-unsettled keeps the paired run going.
  "$SILO" dem --quiet --allow-unsettled --config "$ROOT/configs/goda_ebert.ini" --out "$OUT/silo_t$np" --threads "$np" \
    --set dem.grains="$N" --set dem.dt=1e-5 --set dem.restitution=0.5 --set dem.friction=0.5 \
    --set dem.wall_friction=0.5 --set dem.settle_time="$T_STOP" --set dem.max_time="$T_STOP" \
    --set dem.average_time=0.02 --set dem.output_every=2000
done

python3 - "$OUT" "$N" "$CORES" <<'PY'
import json, re, sys, csv, os
out, n, cores = sys.argv[1], int(sys.argv[2]), sys.argv[3].split()
d, L = 0.006, 0.162
def liggghts_rates(log):
    # "Loop time of T on P procs for S steps with N atoms", one per segment:
    # per-segment rates and the whole run's (N sum S / sum T)
    rates, steps, secs = [], 0, 0.0
    for m in re.finditer(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", open(log).read()):
        t, s, a = float(m.group(1)), int(m.group(3)), int(m.group(4))
        rates.append(a * s / t)
        steps, secs = steps + s, secs + t
    return rates, (n * steps / secs if secs > 0 else float("nan"))
def liggghts_walls(dump):
    lines = open(dump).read().splitlines()
    i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[i].split()[2:]
    band = {}
    for l in lines[i + 1:]:
        v = dict(zip(cols, map(float, l.split())))
        k = int(v["z"] / (2 * d))
        p = abs(v["f_force_wx0[1]"]) + abs(v["f_force_wx1[1]"]) + abs(v["f_force_wy0[2]"]) + abs(v["f_force_wy1[2]"])
        band[k] = band.get(k, 0.0) + p
    return {k: f / (4 * L * 2 * d) for k, f in band.items()}
rows = []
for np in cores:
    lr, whole = liggghts_rates(os.path.join(out, f"log.np{np}"))
    s = json.load(open(os.path.join(out, f"silo_t{np}", "dem_summary.json")))
    rows.append((np, lr, whole, s["grain_steps_per_s"], s))
print(f"grains {n}; grain-steps/s over the same number of steps (whole run: fall, impact, settling)")
for np, lr, whole, sr, s in rows:
    print(f"  {np} core(s): LIGGGHTS {whole:.3g} (segments " + " ".join(f"{r:.3g}" for r in lr) +
          f") | silo {sr:.3g} | silo / LIGGGHTS = {sr / whole:.2f}")
if len(rows) == 2:
    print(f"  speed-up on 2 cores: LIGGGHTS {rows[1][2] / rows[0][2]:.2f}, silo {rows[1][3] / rows[0][3]:.2f}")
# wall pressure per 2 d band above the floor
lw = liggghts_walls(os.path.join(out, f"dump.final_np{cores[0]}"))
s = rows[0][4]
surface = s["packing"]["surface_height_m"]
silo = [(surface - float(r["z_m"]), float(r["p_h_Pa"])) for r in csv.DictReader(l for l in open(os.path.join(out, f"silo_t{cores[0]}", "dem_layers.csv")) if not l.startswith("#"))]
print("\nheight_d  p_h_LIGGGHTS_Pa  p_h_silo_Pa   (2 d bands from the floor; silo bands run from its surface)")
for k in sorted(lw):
    zc = (k + 0.5) * 2 * d
    near = min(silo, key=lambda r: abs(r[0] - zc)) if silo else (0, float("nan"))
    print(f"{zc / d:8.1f}  {lw[k]:15.1f}  {near[1]:11.1f}")
print(f"\nsilo: floor {s['totals']['floor_fraction']:.3f} of the weight, walls {s['totals']['wall_fraction']:.3f}, "
      f"packing {s['packing']['bulk']:.3f}, surface {surface / d:.1f} d")
PY
