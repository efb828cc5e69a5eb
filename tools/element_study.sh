#!/usr/bin/env bash
# Issue 22's figures for `silo element` on one config (default
# configs/compare_square.ini's grains): each test of N grains (default
# 5,000) timed on this machine; the triaxial at the default rate and at half
# of it (quasi-static: the angles may change by less than their spread);
# dense (prepared frictionless) against loose (prepared at the test's
# friction); frictionless grains; K0 against Jaky's 1 - sin phi_cs.
# Resumable: a finished run (its element_summary.json) is not run again.
# usage: tools/element_study.sh [CONFIG [GRAINS [OUT]]]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
silo=${SILO:-$root/build/release/bin/silo}
config=${1:-$root/configs/compare_square.ini}
grains=${2:-5000}
out=${3:-$root/out/element_study}
mkdir -p "$out"
run() {  # name, then silo element's arguments
  local name=$1
  shift
  [ -f "$out/$name/element_summary.json" ] && return 0
  local start
  start=$(date +%s%N)
  "$silo" element --quiet --allow-unsettled --config "$config" --set element.grains="$grains" --out "$out/$name.tmp" "$@"
  echo $(( ($(date +%s%N) - start) / 1000000 )) > "$out/$name.tmp/wall_ms"
  rm -rf "${out:?}/$name"
  mv "$out/$name.tmp" "$out/$name"
}
run oedometer --test oedometer
run triaxial_dense --test triaxial --set element.prep_friction=0
run triaxial_dense_half_rate --test triaxial --set element.prep_friction=0 --set element.inertial_number=1e-4
run triaxial_loose --test triaxial
run triaxial_frictionless --test triaxial --set dem.friction=0
/usr/bin/python3 - "$out" <<'PY'
import json, math, os, sys
out = sys.argv[1]
def load(name):
    s = json.load(open(os.path.join(out, name, "element_summary.json")))
    s["wall_s"] = int(open(os.path.join(out, name, "wall_ms")).read()) / 1000
    return s
print(f"{'run':<28} {'wall s':>7}  result")
for name in ("triaxial_dense", "triaxial_dense_half_rate", "triaxial_loose", "triaxial_frictionless"):
    s = load(name)
    t = s["triaxial"]
    runs = "; ".join(f"{r['confining_Pa']/1e3:g} kPa: packing {r['preparation']['box']['packing']:.3f}, "
                     f"phi_peak {r['phi_peak_deg']:.2f} at {100*r['strain_at_peak']:.1f} %, "
                     f"phi_cs {r['phi_cs_deg']:.2f} +- {r['phi_cs_spread_deg']:.2f}, psi {r['dilatancy_angle_deg']:.2f}, "
                     f"I <= {r['max_inertial']:.2g}" for r in t["runs"])
    print(f"{name:<28} {s['wall_s']:>7.1f}  "
          f"envelope peak {t['peak_envelope']['friction_angle_deg']:.2f} deg (c {t['peak_envelope']['cohesion_Pa']:.0f} Pa), "
          f"critical {t['critical_envelope']['friction_angle_deg']:.2f} deg (c {t['critical_envelope']['cohesion_Pa']:.0f} Pa); {runs}; valid {s['valid']}")
s = load("oedometer")
o = s["oedometer"]
levels = ", ".join(f"{'+' if l['loading'] else '-'}{l['target_Pa']/1e3:g} kPa K0 {l['K0']:.3f}" for l in o["levels"])
phi_cs = load("triaxial_loose")["triaxial"]["critical_envelope"]["friction_angle_deg"]
jaky = 1 - math.sin(math.radians(phi_cs))
print(f"{'oedometer':<28} {s['wall_s']:>7.1f}  {levels}; prepared packing {o['preparation']['box']['packing']:.3f}; "
      f"I <= {o['max_inertial']:.2g}; valid {s['valid']}")
print(f"K0 at the top of the first loading {o['K0_loading_top']:.3f}; Jaky 1 - sin phi_cs (loose triaxial's "
      f"critical envelope, {phi_cs:.2f} deg) {jaky:.3f}: difference {o['K0_loading_top'] - jaky:+.3f}")
PY
