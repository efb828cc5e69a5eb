#!/usr/bin/env python3
"""The rain-filling cross-check of issue 17: `silo dem` against LIGGGHTS.

  rain_report.py params CONFIG [GRAINS]
      prints the LIGGGHTS deck's -var arguments (tools/liggghts/in.silo_rain)
      for the scenario of CONFIG (configs/compare_square.ini): geometry,
      material, rate, and the inserter's period and slab as silo's inserter
      chooses them (src/dem/insertion.cpp), so both codes rain alike.
  rain_report.py scenario CONFIG [GRAINS]
      the same values as JSON (the script keeps them in OUT/scenario.json).
  rain_report.py report OUT [N ...]
      reads only what the runs wrote: OUT/silo_<i>/dem_layers.csv and
      dem_summary.json, OUT/liggghts_<i>/dump.rain_<i>.<step> and log.rain;
      prints p_h and p_w per band for both codes (mean and half-range of the
      realisations), the wall share of the weight and the bulk packing; with
      N ... only those realisations.

LIGGGHTS' dumps get silo's own measurement rule (src/dem/measure.cpp): top =
highest grain top, bulk packing over 0.2..0.8 of it, surface H_fill = V_solid /
(A phi_bulk), 2 d bands from that surface down with the remainder joined to the
bottom band, wall forces binned by the contact point's height (on a vertical
plane the grain centre's), the layout taken at the first sample.
"""
import configparser
import csv
import glob
import json
import math
import os
import re
import sys

G = 9.81          # silo's gravity_m_s2
SLAB_PACKING = 0.15


def read_config(path):
    c = configparser.ConfigParser(inline_comment_prefixes=("#", ";"))
    c.read(path)
    s, m, dem = c["silo"], c["material"], c["dem"]
    d = float(m["grain_diameter"])
    return {
        "L": float(s["side"]), "H": float(s["height"]), "D": d, "RHO": float(m["density"]),
        "MU": float(dem["friction"]), "MUW": float(dem["wall_friction"]),
        "N": int(dem["grains"]), "RATE": float(dem["rate"]), "V0": float(dem.get("insert_speed", "0")),
        "SETTLE_T": float(dem["settle_time"]), "MAXT": float(dem["max_time"]),
        "AVG_T": float(dem.get("average_time", "0.02")), "CHECK": int(dem.get("output_every", "1000")),
        "DT": float(dem["dt"]),
    }


def inserter(c):
    """silo's batch period (steps) and slab height: the smallest k with
    h = v0 T + g T^2 / 2 >= d and the batch at most 15 % solid in its slab."""
    area, v_grain = c["L"] ** 2, math.pi * c["D"] ** 3 / 6
    z_top = c["H"] - 0.5 * c["D"]
    k = 1
    while True:
        t = k * c["DT"]
        h = c["V0"] * t + 0.5 * G * t * t
        if z_top - h < 2 * c["D"]:
            sys.exit(f"rate {c['RATE']} grains/s: more than silo's inserter takes")
        if h >= c["D"] and c["RATE"] * t * v_grain <= SLAB_PACKING * area * h:
            return k, h
        k += 1


def params(config, grains=None):
    c = read_config(config)
    if grains:
        c["N"] = int(grains)
    every, slab = inserter(c)
    m = c["RHO"] * math.pi * c["D"] ** 3 / 6
    avg_steps = round(c["AVG_T"] / c["DT"])
    v = {"L": c["L"], "H": c["H"], "D": c["D"], "RHO": c["RHO"], "MU": c["MU"], "MUW": c["MUW"],
         "N": c["N"], "RATE": c["RATE"], "V0": c["V0"], "EVERY": every, "SLAB": f"{slab:.9g}",
         "SETTLE_T": c["SETTLE_T"], "MAXT": c["MAXT"], "CHECK": c["CHECK"],
         "KESTOP": f"{1e-5 * c['N'] * m * G * c['D']:.6g}",  # silo's settle_kinetic * N m g d
         "AVGSTEPS": avg_steps, "AVGEVERY": max(1, avg_steps // 4)}
    return v


def data_lines(path):
    """The file's lines without '#' lines (a run that did not settle marks its CSVs)."""
    with open(path) as f:
        return [l for l in f if not l.startswith("#")]


# ---- LIGGGHTS -----------------------------------------------------------
SIDES = (("wx0", 1), ("wx1", 1), ("wy0", 2), ("wy1", 2))  # wall, normal component


def read_dump(path):
    lines = open(path).read().splitlines()
    i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[i].split()[2:]
    return [dict(zip(cols, map(float, l.split()))) for l in lines[i + 1:] if l.strip()]


def band_layout(grains, area, perimeter, band):
    """silo's make_bands (measure.cpp) for a flat floor at z = 0."""
    top = max(g["z"] + g["radius"] for g in grains)
    vol = lambda g: 4.0 / 3.0 * math.pi * g["radius"] ** 3
    solid = sum(vol(g) for g in grains)
    z_lo, z_hi = 0.2 * top, 0.8 * top
    phi = sum(vol(g) for g in grains if z_lo <= g["z"] < z_hi) / (area * (z_hi - z_lo))
    surface = min(top, solid / (area * phi)) if phi > 0.05 else top
    bands = max(1, int(math.floor(surface / band + 1e-9)))
    heights = [band] * (bands - 1) + [surface - band * (bands - 1)]
    return {"top": top, "phi": phi, "surface": surface, "bands": bands, "heights": heights,
            "wall_area": [perimeter * h for h in heights]}


def band_of(layout, z, band):
    k = math.floor((layout["surface"] - z) / band)
    return 0 if not k >= 0 else min(int(k), layout["bands"] - 1)


def liggghts_run(folder, tag, L, d):
    dumps = sorted(glob.glob(os.path.join(folder, f"dump.rain_{tag}.*")), key=lambda p: int(p.rsplit(".", 1)[1]))
    if not dumps:
        return None
    band, area, perimeter = 2 * d, L * L, 4 * L
    layout = None
    normal = vertical = None
    tot = {"weight": 0.0, "floor": 0.0, "wall_vertical": 0.0, "wall_normal": 0.0}
    for path in dumps:
        grains = read_dump(path)
        if layout is None:
            layout = band_layout(grains, area, perimeter, band)
            normal, vertical = [0.0] * layout["bands"], [0.0] * layout["bands"]
        for g in grains:
            tot["weight"] += g["mass"] * G
            tot["floor"] += g["f_force_wz0[3]"]
            k = band_of(layout, g["z"], band)
            for wall, c in SIDES:
                fn, fz = abs(g[f"f_force_{wall}[{c}]"]), g[f"f_force_{wall}[3]"]
                normal[k] += fn
                vertical[k] += fz
                tot["wall_normal"] += fn
                tot["wall_vertical"] += fz
    n = len(dumps)
    log = os.path.join(folder, "log.rain")
    text = open(log).read() if os.path.exists(log) else ""
    m = re.search(r"RAIN (settled|time_limit) at t = ([0-9.eE+-]+)", text)
    nb = layout["bands"]
    # index j from the floor: silo's band k = bands - 1 - j
    rows = [{"z": layout["surface"] - band * k - 0.5 * layout["heights"][k],
             "p_h": normal[k] / (n * layout["wall_area"][k]),
             "p_w": vertical[k] / (n * layout["wall_area"][k])} for k in reversed(range(nb))]
    return {"rows": rows, "samples": n, "grains": len(grains),
            "wall_fraction": tot["wall_vertical"] / tot["weight"],
            "floor_fraction": tot["floor"] / tot["weight"],
            "mobilised": tot["wall_vertical"] / tot["wall_normal"] if tot["wall_normal"] else float("nan"),
            "wall_normal_N": tot["wall_normal"] / n, "packing": layout["phi"], "surface": layout["surface"],
            "stop": (m.group(1), float(m.group(2))) if m else ("?", float("nan")), **loops(text)}


def loops(log_text):
    """MPI ranks and the summed loop time of the log's runs."""
    found = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs", log_text)
    return {"ranks": int(found[0][1]) if found else 0, "seconds": sum(float(t) for t, _ in found)}


# ---- silo ------------------------------------------------------------------
def silo_run(folder):
    summary = os.path.join(folder, "dem_summary.json")
    if not os.path.exists(summary):
        return None
    s = json.load(open(summary))
    surface = s["packing"]["surface_height_m"]
    rows = [{"z": surface - float(r["z_m"]), "p_h": float(r["p_h_Pa"]), "p_w": float(r["p_w_Pa"])}
            for r in csv.DictReader(data_lines(os.path.join(folder, "dem_layers.csv")))]
    rows.reverse()  # from the floor up
    t = s["totals"]
    return {"rows": rows, "samples": s["counts"]["samples"], "grains": s["counts"]["grains"],
            "wall_fraction": t["wall_fraction"], "floor_fraction": t["floor_fraction"],
            "mobilised": t["mobilised_wall_friction"], "wall_normal_N": t["wall_normal_N"],
            "packing": s["packing"]["bulk"], "surface": surface,
            "stop": (s["stop"]["reason"], s["stop"]["time_s"]), "valid": s.get("valid"),
            "insertion": (s["insertion"]["batch_steps"], s["insertion"]["slab_m"]), "threads": s.get("threads"),
            "seconds": s["elapsed_s"]}


# ---- report ----------------------------------------------------------------
def spread(values):
    v = [x for x in values if x is not None and not math.isnan(x)]
    if not v:
        return float("nan"), float("nan")
    return sum(v) / len(v), (max(v) - min(v)) / 2


def std_error(a, b):
    """Standard error of mean(a) - mean(b) from the sample variances."""
    var = lambda v: sum((x - sum(v) / len(v)) ** 2 for x in v) / (len(v) - 1) if len(v) > 1 else float("nan")
    return math.sqrt(var(a) / len(a) + var(b) / len(b))


def z_score(a, b):
    e = std_error(a, b)
    return f"{(spread(a)[0] - spread(b)[0]) / e:+.1f}" if e > 0 else "-"


def fmt(values, digits=0):
    m, h = spread(values)
    if math.isnan(m):
        return "-"
    return f"{m:.{digits}f} ± {h:.{digits}f}" if len([x for x in values if x is not None]) > 1 else f"{m:.{digits}f}"


def report(out, only=()):
    cfg = json.load(open(os.path.join(out, "scenario.json")))
    d, L = float(cfg["D"]), float(cfg["L"])
    runs = sorted({re.sub(r"^(silo|liggghts)_", "", os.path.basename(p))
                   for p in glob.glob(os.path.join(out, "silo_*")) + glob.glob(os.path.join(out, "liggghts_*"))},
                  key=int)
    if only:
        runs = [r for r in runs if r in only]
    silo = [r for r in (silo_run(os.path.join(out, f"silo_{i}")) for i in runs) if r]
    lig = [r for r in (liggghts_run(os.path.join(out, f"liggghts_{i}"), i, L, d) for i in runs) if r]
    if not silo and not lig:
        sys.exit(f"nothing to report in {out}")
    print(f"# rain filling: silo dem ({len(silo)} realisations) against LIGGGHTS ({len(lig)})")
    for name, rs in (("silo", silo), ("LIGGGHTS", lig)):
        for i, r in enumerate(rs):
            extra = (f", valid {r['valid']}, {r['threads']} thread(s), inserter {r['insertion'][0]} steps / "
                     f"slab {r['insertion'][1] * 1e3:.3f} mm" if name == "silo" else f", {r['ranks']} MPI rank(s)") + \
                f", {r['seconds']:.0f} s wall"
            print(f"  {name} {i + 1}: {r['grains']} grains, {r['stop'][0]} at t = {r['stop'][1]:.3f} s, "
                  f"{r['samples']} samples, surface {r['surface'] / d:.2f} d{extra}")
    nb = max(len(r["rows"]) for r in silo + lig)
    print("\n2 d bands from the floor (band 1 at the floor holds the remainder: 2-4 d; each code's bands"
          " run from its own surface); mean ± half-range of the realisations, Pa")
    print("| band | z/d silo | z/d LIGGGHTS | p_h silo | p_h LIGGGHTS | p_w silo | p_w LIGGGHTS | p_h silo/L | p_w silo/L |")
    print("|---|---|---|---|---|---|---|---|---|")
    col = lambda rs, j, key: [r["rows"][j][key] if j < len(r["rows"]) else None for r in rs]
    for j in range(nb):
        zs, zl = col(silo, j, "z"), col(lig, j, "z")
        hs, hl, ws, wl = col(silo, j, "p_h"), col(lig, j, "p_h"), col(silo, j, "p_w"), col(lig, j, "p_w")
        # no ratio where LIGGGHTS' value is near zero (p_w changes sign up the wall)
        ratio = lambda a, b: f"{spread(a)[0] / spread(b)[0]:.2f}" if abs(spread(b)[0]) >= 20 else "-"
        print(f"| {j + 1} | {fmt([z / d if z is not None else None for z in zs], 1)} | "
              f"{fmt([z / d if z is not None else None for z in zl], 1)} | {fmt(hs)} | {fmt(hl)} | {fmt(ws, 1)} | "
              f"{fmt(wl, 1)} | {ratio(hs, hl)} | {ratio(ws, wl)} |")
    print()
    rms = lambda v: math.sqrt(sum(x * x for x in v) / len(v)) if v else float("nan")
    for key in ("p_h", "p_w"):
        diff, err = [], []
        for j in range(nb):
            a, b = col(silo, j, key), col(lig, j, key)
            if None in a + b:
                continue
            diff.append(spread(a)[0] - spread(b)[0])
            err.append(std_error(a, b))
        print(f"{key} over the {len(diff)} bands both codes have in every realisation: rms(silo - LIGGGHTS) "
              f"{rms(diff):.1f} Pa, mean {sum(diff) / max(1, len(diff)):+.1f} Pa; rms standard error of that "
              f"difference from the realisations' scatter {rms(err):.1f} Pa (noise alone: about equal)")
    print("\n| | silo | LIGGGHTS | (silo - LIGGGHTS) / its standard error |")
    print("|---|---|---|---|")
    for key, label, digits in (("wall_fraction", "wall share of the weight", 3),
                               ("floor_fraction", "floor share of the weight", 3),
                               ("mobilised", "mobilised wall friction ΣF_t,z/ΣF_n", 3),
                               ("wall_normal_N", "side-wall normal force ΣF_n, N", 2),
                               ("packing", "bulk packing (0.2-0.8 of the top)", 4)):
        print(f"| {label} | {fmt([r[key] for r in silo], digits)} ({', '.join(f'{r[key]:.{digits}f}' for r in silo)}) | "
              f"{fmt([r[key] for r in lig], digits)} ({', '.join(f'{r[key]:.{digits}f}' for r in lig)}) | "
              f"{z_score([r[key] for r in silo], [r[key] for r in lig])} |")
    hs, hl = [r["surface"] / d for r in silo], [r["surface"] / d for r in lig]
    print(f"| surface H_fill / d | {fmt(hs, 2)} | {fmt(hl, 2)} | {z_score(hs, hl)} |")


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] in ("params", "scenario"):
        v = params(sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None)
        print(" ".join(f"-var {k} {val}" for k, val in v.items()) if sys.argv[1] == "params" else json.dumps(v))
    elif len(sys.argv) >= 3 and sys.argv[1] == "report":
        report(sys.argv[2], sys.argv[3:])
    else:
        sys.exit(__doc__)
