#!/usr/bin/env python3
"""Plots of `silo element`'s outputs, from its CSV and JSON only.

usage: tools/plot_element.py OUT_DIR
  element_triaxial.csv  -> element_triaxial.png: mobilised friction and
                           volumetric strain against axial strain, one line
                           per confining stress;
  element_oedometer.csv -> element_oedometer.png: K0 against the vertical
                           stress, loading and unloading, with Jaky's 1 - sin phi.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def main(out):
    summary = json.load(open(os.path.join(out, "element_summary.json")))
    made = []
    tri = os.path.join(out, "element_triaxial.csv")
    if os.path.exists(tri):
        data = rows(tri)
        fig, (a, b) = plt.subplots(2, 1, figsize=(6, 7), sharex=True)
        for sc in sorted({float(r["confining_Pa"]) for r in data}):
            rs = [r for r in data if float(r["confining_Pa"]) == sc]
            e = [100 * float(r["axial_strain"]) for r in rs]
            phi = [math.degrees(math.asin(max(-1, min(1, float(r["sin_phi_mobilised"]))))) for r in rs]
            a.plot(e, phi, label=f"sigma_3 = {sc / 1e3:g} kPa")
            b.plot(e, [100 * float(r["volumetric_strain"]) for r in rs])
        t = summary["triaxial"]
        a.axhline(t["critical_envelope"]["friction_angle_deg"], color="k", ls=":", label="phi_cs (envelope)")
        a.axhline(t["config_friction_angle_deg"], color="grey", ls="--", label="config friction_angle")
        a.set_ylabel("mobilised friction angle (deg)")
        a.legend()
        b.set_xlabel("axial strain (%)")
        b.set_ylabel("volumetric strain (%, compression +)")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "element_triaxial.png"), dpi=120)
        made.append("element_triaxial.png")
    oed = os.path.join(out, "element_oedometer.csv")
    if os.path.exists(oed):
        data = rows(oed)
        fig, ax = plt.subplots(figsize=(6, 4))
        for flag, name, style in (("1", "loading", "o-"), ("0", "unloading", "s--")):
            rs = [r for r in data if r["loading"] == flag]
            ax.plot([float(r["sigma_v_Pa"]) / 1e3 for r in rs], [float(r["K0"]) for r in rs], style, label=name)
        o = summary["oedometer"]
        ax.axhline(o["jaky_K0_config_phi"], color="grey", ls="--", label="Jaky, config phi")
        if "jaky_K0_measured_phi_cs" in o:
            ax.axhline(o["jaky_K0_measured_phi_cs"], color="k", ls=":", label="Jaky, measured phi_cs")
        ax.set_xlabel("sigma_v (kPa)")
        ax.set_ylabel("K0 = sigma_h / sigma_v")
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(out, "element_oedometer.png"), dpi=120)
        made.append("element_oedometer.png")
    print("wrote " + ", ".join(made) if made else "nothing to plot in " + out)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
