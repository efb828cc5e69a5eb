#!/usr/bin/env bash
# The DEM of one config run twice: by `silo dem`, and by LIGGGHTS-PUBLIC 3.8
# (Debian's `liggghts`) on the deck `silo export liggghts` writes, measured
# back by `silo import liggghts`. LIGGGHTS runs once per entry of RANKS (a
# run on 1 rank and one on 2 are two realisations: the decomposition changes
# the order of the sums, and the bed's chaos does the rest). Prints, per band,
# p_v, p_h and p_w of silo dem and of each LIGGGHTS run, and whether silo
# lies within the LIGGGHTS runs' spread; writes OUT/roundtrip.tsv.
#
# usage: tools/liggghts_roundtrip.sh CONFIG OUT [--set KEY=VALUE ...]
#   env: SILO=path/to/silo  RANKS="1 2" (LIGGGHTS ranks, one run each)
#        THREADS=2 (silo dem)  REPORT_ONLY=1 (no runs)
# Resumable: a step whose output is there is not run again.
# e.g. tools/liggghts_roundtrip.sh configs/goda_ebert.ini out/rt_ge --set dem.grains=20000 --set dem.dt=1e-5
set -euo pipefail
[ $# -ge 2 ] || { sed -n 2,16p "$0" >&2; exit 2; }
CONFIG=$1 OUT=$2
shift 2
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SILO=${SILO:-$ROOT/build/release/bin/silo}
RANKS=${RANKS:-"1 2"}
THREADS=${THREADS:-2}
[ -x "$SILO" ] || { echo "no silo binary at $SILO (set SILO=...)" >&2; exit 2; }
if ! command -v liggghts >/dev/null; then
  echo "installing Debian's liggghts ..." >&2
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq liggghts openmpi-bin >/dev/null
fi
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
CONFIG=$(cd "$(dirname "$CONFIG")" && pwd)/$(basename "$CONFIG")
sets=("$@")

if [ -z "${REPORT_ONLY:-}" ]; then
  for np in $RANKS; do
    run=$OUT/liggghts_np$np
    if [ ! -f "$run/done" ]; then
      rm -rf "$run"
      "$SILO" export liggghts --quiet --config "$CONFIG" "${sets[@]}" --out "$run"
      echo "LIGGGHTS on $np rank(s) in $run ..." >&2
      start=$(date +%s.%N)
      if [ "$np" = 1 ]; then
        (cd "$run" && liggghts -in in.silo -log log.lammps >stdout.txt)
      else
        (cd "$run" && mpirun --allow-run-as-root --oversubscribe -np "$np" liggghts -in in.silo -log log.lammps \
          >stdout.txt)
      fi
      python3 -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$start" "$(date +%s.%N)" >"$run/seconds"
      grep -h "^SILO" "$run/stdout.txt" >&2 || true
      touch "$run/done"
    fi
    [ -f "$run/import/dem_summary.json" ] ||
      "$SILO" import liggghts "$run"/dump.atoms.* $([ -f "$run/mesh_forces.txt" ] && echo "$run/mesh_forces.txt") \
        --quiet --allow-unsettled --config "$CONFIG" "${sets[@]}" --out "$run/import"
  done
  if [ ! -f "$OUT/silo_dem/dem_summary.json" ]; then
    echo "silo dem on $THREADS thread(s) ..." >&2
    "$SILO" dem --quiet --allow-unsettled --config "$CONFIG" "${sets[@]}" --threads "$THREADS" --out "$OUT/silo_dem"
  fi
fi

/usr/bin/python3 - "$OUT" $RANKS <<'PY'
import csv, json, os, sys
out, ranks = sys.argv[1], sys.argv[2:]
def profile(d):
    rows = list(csv.DictReader(l for l in open(os.path.join(d, "dem_layers.csv")) if not l.startswith("#")))
    return {int(r["layer"]): r for r in rows}
def summary(d):
    return json.load(open(os.path.join(d, "dem_summary.json")))
runs = [("silo dem", os.path.join(out, "silo_dem"))] + [
    ("LIGGGHTS %s rank%s" % (np, "" if np == "1" else "s"), os.path.join(out, "liggghts_np%s" % np, "import"))
    for np in ranks]
prof = [profile(d) for _, d in runs]
summ = [summary(d) for _, d in runs]
print("%-22s %8s %8s %8s %8s %8s %8s %6s %s" % ("run", "grains", "packing", "H_fill_m", "floor", "walls",
                                                "balance", "valid", "seconds"))
for (name, d), s in zip(runs, summ):
    secs = s.get("run_s")
    if secs is None:
        try:
            secs = float(open(os.path.join(os.path.dirname(d), "seconds")).read())
        except OSError:
            secs = float("nan")
    t = s["totals"]
    print("%-22s %8d %8.4f %8.4f %8.4f %8.4f %8.1e %6s %.0f" % (
        name, s["counts"]["grains"], s["packing"]["bulk"], s["packing"]["surface_height_m"], t["floor_fraction"],
        t["wall_fraction"], t["balance_error"], s["valid"], secs))
bands = sorted(set.intersection(*[set(p) for p in prof]))
cols = ["p_v_Pa", "p_h_Pa", "p_w_Pa"]
lines = ["band\tz_m\t" + "\t".join("%s_%s" % (c, i) for c in cols for i in range(len(runs))) + "\twithin_spread"]
print("\nper band (z from the surface): silo dem | LIGGGHTS runs; 'in' where |silo - mean(LIGGGHTS)| <= "
      "the LIGGGHTS runs' range (p_v, p_h)")
inside = counted = 0
for b in bands:
    z = float(prof[0][b]["z_m"])
    vals = {c: [float(p[b][c]) for p in prof] for c in cols}
    ok = []
    for c in ("p_v_Pa", "p_h_Pa"):
        lig = vals[c][1:]
        if len(lig) < 2:
            continue
        mean = sum(lig) / len(lig)
        ok.append(abs(vals[c][0] - mean) <= max(lig) - min(lig))
    flag = "in" if ok and all(ok) else ("out" if ok else "-")
    if ok:
        counted += 1
        inside += all(ok)
    print("%3d z=%6.3f  " % (b, z) + "   ".join(
        "%s %s" % (c[:3], " ".join("%8.1f" % v for v in vals[c])) for c in cols) + "  " + flag)
    lines.append("%d\t%.6g\t" % (b, z) + "\t".join("%.6g" % v for c in cols for v in vals[c]) + "\t" + flag)
if counted:
    print("\n%d of %d bands within the range of the LIGGGHTS runs" % (inside, counted))
if len(runs) == 3 and bands:
    # Were silo a third realisation of the same scatter s per band, silo -
    # mean(L1, L2) would scatter as sqrt(3/2) s and L1 - L2 as sqrt(2) s: the
    # ratio of their rms over the bands is then about sqrt(3/4) = 0.87.
    print("\nrms over the bands: silo - mean(LIGGGHTS) against LIGGGHTS 1 - 2 (a third realisation: ratio ~0.87)")
    for c in cols:
        d = [float(prof[0][b][c]) - 0.5 * (float(prof[1][b][c]) + float(prof[2][b][c])) for b in bands]
        e = [float(prof[1][b][c]) - float(prof[2][b][c]) for b in bands]
        rd = (sum(x * x for x in d) / len(d)) ** 0.5
        re_ = (sum(x * x for x in e) / len(e)) ** 0.5
        mean = sum(d) / len(d)
        print("  %s: %8.2f Pa against %8.2f Pa, ratio %.2f; mean difference %+.2f Pa" % (
            c, rd, re_, rd / re_ if re_ > 0 else float("nan"), mean))
open(os.path.join(out, "roundtrip.tsv"), "w").write("\n".join(lines) + "\n")
PY
