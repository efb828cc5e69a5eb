#!/usr/bin/env bash
# How far a calibrated CA stands from the DEM of a silo (issue 17): on the
# silo it was fitted on (target 10 %) or on another (20 %). Runs the
# calibrated CA's ensemble on SILO.ini, filled to the DEM bed's height, and
# prints the RMS misfit of p_h and p_w over the DEM's vertical-wall bands,
# relative to the DEM's maximum (docs/calibration.md), for the calibrated CA,
# Janssen (mean values, the DEM's packing) and EN 1991-4's filling loads.
# The DEM's bands are averaged in consecutive groups to at least 4 grain
# diameters first, as silo calibrate does (calibrate.band_height).
# usage: tools/calibration_check.sh SILO.ini CALIBRATION.ini DEM_RUN_DIR [runs]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
silo=${SILO:-$root/build/release/bin/silo}
[ $# -ge 3 ] || { echo "usage: $0 SILO.ini CALIBRATION.ini DEM_RUN_DIR [runs]" >&2; exit 2; }
config=$1 calibration=$2 dem=$3 runs=${4:-32}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
layers=$(/usr/bin/python3 - "$dem/dem_summary.json" "$config" <<'PY'
import json, math, re, sys
s = json.load(open(sys.argv[1]))
d = float(re.search(r"^grain_diameter\s*=\s*(\S+)", open(sys.argv[2]).read(), re.M).group(1))
print(max(1, round(s["packing"]["surface_height_m"] / (d * math.sqrt(2 / 3)))))
PY
)
"$silo" ensemble --quiet --config "$config" --config "$calibration" --set ca.layers="$layers" \
  --set ensemble.runs="$runs" --out "$tmp/ca"
d=$(/usr/bin/python3 -c 'import re,sys; print(re.search(r"^grain_diameter\s*=\s*(\S+)", open(sys.argv[1]).read(), re.M).group(1))' "$config")
/usr/bin/python3 - "$dem" "$tmp/ca/ensemble_layers.csv" "$d" <<'PY'
import bisect, csv, json, math, sys
def rows(path):
    return list(csv.DictReader(l for l in open(path) if not l.startswith("#")))
s = json.load(open(sys.argv[1] + "/dem_summary.json"))
if not s["valid"]:
    sys.exit(f"the DEM run is not valid: {s['invalid_reasons']}")
dem, ca = rows(sys.argv[1] + "/dem_layers.csv"), rows(sys.argv[2])
z_ca = [float(r["z_m"]) for r in ca]
def at(col, z):
    j = min(max(bisect.bisect_left(z_ca, z), 1), len(z_ca) - 1)
    t = (z - z_ca[j - 1]) / (z_ca[j] - z_ca[j - 1])
    return float(ca[j - 1][col]) + t * (float(ca[j][col]) - float(ca[j - 1][col]))
bands = [r for r in dem if 0 < float(r["z_m"]) <= z_ca[-1]]
# consecutive bands averaged to >= 4 d (silo calibrate's calibrate.band_height)
spacing = (float(bands[-1]["z_m"]) - float(bands[0]["z_m"])) / max(1, len(bands) - 1)
k = max(1, round(4 * float(sys.argv[3]) / spacing))
bands = [{c: sum(float(r[c]) for r in bands[i:i + k]) / k for c in bands[i]}
         for i in range(0, len(bands) - k + 1, k)]
def misfit(model):
    out = []
    for q in ("p_h", "p_w"):
        ref = [float(r[q + "_Pa"]) for r in bands]
        got = [model(r, q) for r in bands]
        out.append(math.sqrt(sum((a - b) ** 2 for a, b in zip(got, ref)) / len(ref)) / max(map(abs, ref)))
    return out
cal = misfit(lambda r, q: at(q + "_Pa", float(r["z_m"])))
jan = misfit(lambda r, q: float(r[q + "_janssen_model_gamma_Pa"]))
en = misfit(lambda r, q: float(r[{"p_h": "p_hf_en1991_Pa", "p_w": "p_wf_en1991_Pa"}[q]]))
print(f"{len(bands)} DEM bands; misfit p_h / p_w relative to the DEM's maximum:")
for name, m in (("calibrated CA", cal), ("Janssen", jan), ("EN 1991-4 filling", en)):
    print(f"  {name:<18} {m[0]:.3f} / {m[1]:.3f}")
PY
