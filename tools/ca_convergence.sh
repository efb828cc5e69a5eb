#!/usr/bin/env bash
# Grain-size convergence of the CA at fixed silo size: p_h(z)/p_h,sat for
# d = 10, 5 and 2.5 mm in a 0.3 m square, H = 1.2 m (wheat, rough wall), each
# halving compared with the profile before it at the coarser run's depths
# (p_h,sat from each run's own Janssen fit). Prints the fitted z0 and the
# largest and RMS change of the normalised profile. README quotes the table.
# A stochastic rule's single run scatters by some 10 % from layer to layer,
# more than the change sought: RUNS=N compares the means of N-run ensembles.
# usage: [HEIGHT_M=1.2] [RUNS=1] tools/ca_convergence.sh [extra silo options,
#        e.g. --set ca.rule=random]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
silo=${SILO:-$root/build/release/bin/silo}
runs=${RUNS:-1}
command=(ca) prefix=ca column=p_h_Pa
[ "$runs" -gt 1 ] && command=(ensemble --set ensemble.runs="$runs") prefix=ensemble column=p_h_mean_Pa
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
diameters=(0.01 0.005 0.0025)  # m, each half the one before
for d in "${diameters[@]}"; do
  cat >"$tmp/c.ini" <<EOT
[silo]
shape = square
side = 0.3
height = ${HEIGHT_M:-1.2}
[material]
name = wheat
grain_diameter = $d
EOT
  "$silo" "${command[@]}" --config "$tmp/c.ini" --out "$tmp/$d" --quiet "$@"
done
/usr/bin/python3 - "$tmp" $prefix $column "${diameters[@]}" <<'EOT'
import bisect, csv, json, math, sys
tmp, prefix, column, ds = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
def profile(d):
    fit = json.load(open(f"{tmp}/{d}/{prefix}_summary.json"))["fit"]
    rows = list(csv.DictReader(open(f"{tmp}/{d}/{prefix}_layers.csv")))
    return fit, [float(r["z_m"]) for r in rows], [float(r[column]) / fit["p_sat_Pa"] for r in rows]
runs = {d: profile(d) for d in ds}
print(f"{'d_mm':>6} {'layers':>6} {'z0_m':>7} {'p_sat_Pa':>9} {'R2':>6} {'max_change':>10} {'rms_change':>10}")
for i, d in enumerate(ds):
    fit, z, q = runs[d]
    change = ""
    if i > 0:
        _, zc, qc = runs[ds[i - 1]]
        diffs = []
        for zz, qq in zip(zc, qc):  # the finer profile, interpolated at the coarser run's depths
            j = bisect.bisect_left(z, zz)
            if j == 0 or j == len(z):
                continue
            t = (zz - z[j - 1]) / (z[j] - z[j - 1])
            diffs.append(q[j - 1] + t * (q[j] - q[j - 1]) - qq)
        change = f"{max(map(abs, diffs)):10.3f} {math.sqrt(sum(x * x for x in diffs) / len(diffs)):10.3f}"
    print(f"{float(d) * 1e3:6.1f} {len(z):6d} {fit['z0_m']:7.3f} {fit['p_sat_Pa']:9.1f} {fit['r2']:6.3f} {change}")
EOT
