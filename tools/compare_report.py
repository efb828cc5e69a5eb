#!/usr/bin/python3
"""One self-contained HTML page from the output directory of `silo compare`.

usage: compare_report.py OUT_DIR [REPORT.html]   (default OUT_DIR/compare_report.html)

Reads only compare_summary.json, compare_layers.csv, ca/ca_floor.csv and
deposit/deposit_floor.csv (the last two when present). Plots are embedded as
base64 PNG, the CSS is inline, there is no script: the page opens offline.
Exit status: 0 written, 2 an input missing or malformed (one line on stderr
naming the file and the key or column), 1 the report could not be written.
Uses Debian's python3-matplotlib and python3-numpy (run with /usr/bin/python3).
"""
import base64
import csv
import html
import io
import json
import math
import os
import re
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")  # no display: PNGs only
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

QUANTITIES = (
    ("p_h", "horizontal wall pressure p_h"),
    ("p_w", "wall friction (shear) p_w"),
    ("p_v", "vertical pressure p_v"),
)
REFERENCES = ("janssen", "en1991")  # analytic curves, drawn dashed / dotted
# Order of the table and legends; a model not listed here follows, sorted.
MODEL_ORDER = ("janssen", "en1991", "dem", "ca", "ensemble", "deposit", "ca_calibrated")
# A model keeps its colour from one report to the next, whichever others ran.
STYLE = {"janssen": ("black", "--"), "en1991": ("0.45", ":"), "dem": ("tab:green", "-"), "ca": ("tab:blue", "-"),
         "ensemble": ("tab:purple", "-"), "deposit": ("tab:brown", "-"), "ca_calibrated": ("tab:orange", "-")}
COLOURS = ("tab:red", "tab:pink", "tab:olive", "tab:cyan", "tab:gray")  # for models not named above


class InputError(Exception):
    """An input file missing or malformed: exit status 2."""


# ---------------------------------------------------------------- reading


def read_csv(out_dir, rel, required=()):
    """Columns of a silo CSV as float arrays, and its '#' warning lines.

    silo marks a run whose result is not valid with a first line starting
    with '#'; such lines are not data, but the report must show them.
    """
    path = os.path.join(out_dir, rel)
    if not os.path.isfile(path):
        raise InputError(f"{path}: missing")
    with open(path, newline="") as f:
        lines = f.read().splitlines()
    warnings = [ln.lstrip("#").strip() for ln in lines if ln.startswith("#")]
    rows = list(csv.reader(ln for ln in lines if ln.strip() and not ln.startswith("#")))
    if len(rows) < 2:
        raise InputError(f"{path}: no header and data rows")
    header, data = rows[0], rows[1:]
    for col in required:
        if col not in header:
            raise InputError(f"{path}: missing column {col}")
    columns = {}
    for i, col in enumerate(header):
        try:
            columns[col] = np.array([float(r[i]) for r in data])
        except (ValueError, IndexError):
            raise InputError(f"{path}: column {col} has a missing or non-numeric value") from None
    return {"name": rel, "header": header, "cols": columns, "warnings": warnings}


def read_summary(path):
    if not os.path.isfile(path):
        raise InputError(f"{path}: missing")
    try:
        with open(path) as f:
            s = json.load(f)
    except (ValueError, UnicodeDecodeError) as e:
        raise InputError(f"{path}: not JSON ({e})") from None
    for key, kind in (("models", dict), ("reference_model", str)):
        if not isinstance(s.get(key), kind):
            raise InputError(f"{path}: missing or malformed key {key}")
    for name, info in s["models"].items():
        if not isinstance(info, dict):
            raise InputError(f"{path}: models.{name} is not an object")
    return s


def ordered_models(summary):
    names = list(summary["models"])
    known = [m for m in MODEL_ORDER if m in names]
    return known + sorted(m for m in names if m not in known)


def check_layer_columns(layers, models):
    """Every model of the summary must have its three profiles in both forms."""
    need = ["z_m", "z_over_R"]
    for m in models:
        for q, _ in QUANTITIES:
            need += [f"{q}_{m}_Pa", f"{q}_{m}_over_gammaR"]
    for col in need:
        if col not in layers["cols"]:
            raise InputError(f"compare_layers.csv: missing column {col}")


def band_columns(header, quantity, model, suffix):
    """The lowest and highest quantile columns (e.g. p_h_ensemble_q05_Pa, _q95_Pa), or None."""
    pat = re.compile(rf"^{quantity}_{re.escape(model)}_q(\d+)_{suffix}$")
    found = sorted((int(m.group(1)), c) for c in header if (m := pat.match(c)))
    if len(found) < 2:
        return None
    return found[0], found[-1]


# ---------------------------------------------------------------- formatting


def fmt(x):
    """About three significant digits; plain notation where it reads well."""
    if x is None:
        return "—"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, str):
        return x
    if isinstance(x, int):
        return str(x)
    if not isinstance(x, float):
        return json.dumps(x)
    if not math.isfinite(x):
        return str(x)
    if x == 0:
        return "0"
    mag = math.floor(math.log10(abs(x)))
    if -3 <= mag < 5:
        return f"{x:.{max(0, 2 - mag)}f}"
    return f"{x:.3g}"


def esc(x):
    return html.escape(fmt(x))


def flatten(obj, prefix=""):
    """Nested JSON as (dotted key, value) pairs, for key/value tables."""
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from flatten(v, f"{prefix}.{k}" if prefix else k)
    elif isinstance(obj, list) and obj and any(isinstance(v, (dict, list)) for v in obj):
        for i, v in enumerate(obj):
            yield from flatten(v, f"{prefix}[{i}]")
    elif isinstance(obj, list):
        yield prefix, ", ".join(fmt(v) for v in obj) if obj else "—"
    else:
        yield prefix, obj


def kv_table(obj, title):
    rows = "".join(f"<tr><th>{html.escape(k)}</th><td>{esc(v)}</td></tr>" for k, v in flatten(obj))
    return f'<table class="kv"><caption>{html.escape(title)}</caption>{rows}</table>'


def png(fig):
    """The figure as an <img> with its PNG inline (no metadata: no URL in the page)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, metadata={"Software": None})
    plt.close(fig)
    data = base64.b64encode(buf.getvalue()).decode("ascii")
    return f'<img alt="plot" src="data:image/png;base64,{data}">'


# ---------------------------------------------------------------- plots


def model_style(model, models, reference):
    """(colour, linestyle, linewidth): references dashed / dotted, the reference model heavier."""
    others = [m for m in models if m not in STYLE]
    colour, ls = STYLE.get(model) or (COLOURS[others.index(model) % len(COLOURS)], "-")
    return colour, ls, 2.6 if model == reference else 1.5


def legend_label(model, summary):
    info = summary["models"][model]
    label = model
    if model == summary["reference_model"]:
        label += " (reference)"
    if isinstance(info.get("scale"), (int, float)) and info["scale"] < 1:
        label += f" (scale {fmt(float(info['scale']))})"
    if info.get("valid") is False:
        label += " (NOT VALID)"
    return label


def profile_plot(layers, models, summary, quantity, title, form):
    """One quantity of every model against depth, downward; form 'Pa' or 'over_gammaR'."""
    cols = layers["cols"]
    z = cols["z_m"] if form == "Pa" else cols["z_over_R"]
    fig, ax = plt.subplots(figsize=(5.2, 6.2))
    ref = summary["reference_model"]
    for m in models:
        colour, ls, lw = model_style(m, models, ref)
        band = band_columns(layers["header"], quantity, m, form)
        if band:  # the ensemble's spread between its lowest and highest quantile
            (qlo, lo), (qhi, hi) = band
            ax.fill_betweenx(z, cols[lo], cols[hi], color=colour, alpha=0.2, lw=0,
                             label=f"{m} q{qlo:02d}–q{qhi:02d} band")
        ax.plot(cols[f"{quantity}_{m}_{form}"], z, ls=ls, lw=lw, color=colour, label=legend_label(m, summary))
    ax.invert_yaxis()  # depth runs downward, as in the silo
    if form == "Pa":
        ax.set_xlabel(f"{title} (Pa)")
        ax.set_ylabel("depth below the fill surface z (m)")
    else:
        ax.set_xlabel(f"{quantity} / (γ A/U)")
        ax.set_ylabel("z / (A/U)")
        title += ", dimensionless"
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    return png(fig)


def distribution_plot(layers):
    """D_wx_* / D_wy_*: the wall stress distribution factors of rectangular sections, if written."""
    names = [c for c in layers["header"] if c.startswith(("D_wx_", "D_wy_"))]
    if not names:
        return ""
    z = layers["cols"]["z_m"]
    fig, ax = plt.subplots(figsize=(5.2, 6.2))
    for i, c in enumerate(names):
        ls = "-" if c.startswith("D_wx_") else "--"
        ax.plot(layers["cols"][c], z, color=COLOURS[i % len(COLOURS)], ls=ls, label=c)
    ax.invert_yaxis()
    ax.set_xlabel("stress distribution factor D_w (–)")
    ax.set_ylabel("depth below the fill surface z (m)")
    ax.set_title("wall stress distribution factors", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    return png(fig)


def floor_plot(floor, model, info):
    """F_z of each floor grain at its (x, y); markers about one grain across."""
    c = floor["cols"]
    x, y, fz = c["x_m"], c["y_m"], c["F_z_N"]
    # Fixed axes for the map and its colour bar: the marker size below needs
    # the map's final size, which tight_layout and colorbar would change.
    fig = plt.figure(figsize=(5.8, 5.0))
    ax = fig.add_axes([0.15, 0.11, 0.62, 0.8])
    cax = fig.add_axes([0.8, 0.11, 0.03, 0.8])
    ax.set_aspect("equal")
    pad = float(info.get("grain_diameter_m") or 0.0)
    ax.set_xlim(x.min() - pad, x.max() + pad)
    ax.set_ylim(y.min() - pad, y.max() + pad)
    ax.apply_aspect()
    # Marker area in points^2 from the axes' size, so that a grain looks its size.
    box = ax.get_window_extent()
    pts_per_m = min(box.width / np.ptp(ax.get_xlim()), box.height / np.ptp(ax.get_ylim())) * 72 / fig.dpi
    size = (pts_per_m * pad) ** 2 if pad > 0 else 20
    sc = ax.scatter(x, y, c=fz, s=size, cmap="viridis", edgecolors="none")
    fig.colorbar(sc, cax=cax, label="F_z per floor grain (N)")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{model}: floor load, {len(fz)} grains, ΣF_z = {fmt(float(fz.sum()))} N", fontsize=10)
    return png(fig)


# ---------------------------------------------------------------- page sections


def inputs_section(summary):
    """Title block: validity first (it decides whether the rest is a result), then the inputs."""
    ref = summary["reference_model"]
    parts = []
    if summary.get("valid") is False:
        reasons = "".join(f"<li>{html.escape(str(r))}</li>" for r in summary.get("invalid_reasons") or [])
        reasons = reasons or "<li>(no reason given)</li>"
        parts.append(f'<div class="alarm"><b>This comparison is NOT VALID.</b><ul>{reasons}</ul></div>')
    else:
        parts.append('<p class="ok">The comparison is valid.</p>')
    dr = summary.get("depth_range") or {}
    parts.append(
        "<dl>"
        f"<dt>Reference model</dt><dd><b>{html.escape(ref)}</b> (every other model is compared against it)</dd>"
        f"<dt>Depth range</dt><dd>z/(A/U) from {esc(dr.get('z_over_R_from'))} to {esc(dr.get('z_over_R_to'))}</dd>"
        f"<dt>Form</dt><dd>{esc(summary.get('form'))}</dd>"
        f"<dt>Run time</dt><dd>{esc(summary.get('elapsed_s'))} s</dd>"
        "</dl>"
    )
    tables = [kv_table(summary.get("geometry") or {}, "silo geometry"),
              kv_table(summary.get("material") or {}, "material")]
    if summary.get("calibration"):
        tables.append(kv_table(summary["calibration"], "calibrated CA"))
    parts.append('<div class="row">' + "".join(tables) + "</div>")
    inputs = summary.get("inputs") or {}
    rows = "".join(
        f"<tr><th>{html.escape(k)}</th><td>{esc(v.get('value') if isinstance(v, dict) else v)}</td>"
        f"<td class='origin'>{esc(v.get('origin') if isinstance(v, dict) else None)}</td></tr>"
        for k, v in (inputs.get("values") or {}).items()
    )
    parts.append(f'<table class="kv"><caption>inputs (config {esc(inputs.get("config_file"))})</caption>'
                 f"<tr><th>key</th><th>value</th><th>from</th></tr>{rows}</table>")
    if summary.get("references"):
        parts.append(f"<details><summary>reference parameters (Janssen, EN 1991-4)</summary>"
                     f"{kv_table(summary['references'], 'references')}</details>")
    return "<h2>Inputs</h2>" + "".join(parts)


def fit_cells(fit):
    """Janssen fit: status, then p_sat / z0 / K_eff only when the fit is valid, else its reason."""
    if not isinstance(fit, dict):
        return "<td>—</td><td colspan=3>—</td>"
    status = f"<td>{esc(fit.get('status'))}</td>"
    if fit.get("valid"):
        return status + "".join(f"<td>{esc(fit.get(k))}</td>" for k in ("p_sat_Pa", "z0_m", "K_eff"))
    return status + f"<td colspan=3 class='reason'>{esc(fit.get('reason'))}</td>"


def agreement_cells(info, model, ref):
    against = info.get(f"against_{ref}")
    if model == ref:
        return "<td colspan=6 class='reason'>the reference</td>"
    if not isinstance(against, dict):
        return "<td colspan=6>—</td>"
    cells = ""
    for q, _ in QUANTITIES:
        a = against.get(q) or {}
        cells += f"<td>{esc(a.get('rms_relative_to_max'))}</td><td>{esc(a.get('deep_ratio'))}</td>"
    return cells


def agreement_section(summary, models):
    ref = summary["reference_model"]
    head = (
        "<tr><th rowspan=2>model</th><th rowspan=2>valid</th><th rowspan=2>scale</th><th rowspan=2>grain d (m)</th>"
        "<th rowspan=2>packing</th><th rowspan=2>unit weight γ (N/m³)</th><th rowspan=2>time (s)</th>"
        "<th rowspan=2>wall fraction</th><th rowspan=2>mobilised wall friction</th><th rowspan=2>K deep</th>"
        "<th colspan=4>Janssen fit</th>"
        + "".join(f"<th colspan=2>{q} against {html.escape(ref)}</th>" for q, _ in QUANTITIES)
        + "</tr><tr><th>status</th><th>p_sat (Pa)</th><th>z0 (m)</th><th>K_eff</th>"
        + "<th>rms/max</th><th>deep ratio</th>" * len(QUANTITIES) + "</tr>"
    )
    body = ""
    for m in models:
        info = summary["models"][m]
        ok = info.get("valid") is not False
        valid = "yes" if ok else "<b>NO</b>: " + html.escape("; ".join(map(str, info.get("invalid_reasons") or [])))
        cls = ' class="invalid"' if not ok else (' class="ref"' if m == ref else "")
        cells = "".join(f"<td>{esc(info.get(k))}</td>" for k in (
            "scale", "grain_diameter_m", "packing", "unit_weight_N_m3", "seconds",
            "wall_fraction", "mobilised_wall_friction", "K_deep"))
        body += (f"<tr{cls}><th>{html.escape(m)}</th><td>{valid}</td>{cells}"
                 f"{fit_cells(info.get('fit'))}{agreement_cells(info, m, ref)}</tr>")
    return f'<h2>Agreement</h2><div class="scroll"><table class="agree">{head}{body}</table></div>'


def rule_text(summary):
    """The summary's own statement of how rms and deep_ratio are computed, if any model has one."""
    ref = summary["reference_model"]
    for info in summary["models"].values():
        rule = (info.get(f"against_{ref}") or {}).get("rule")
        if rule:
            return rule
    return None


def reading_section(summary):
    ref = summary["reference_model"]
    rule = rule_text(summary)
    rule = (f" In the summary's words: <q>{html.escape(rule)}</q>." if rule else "")
    return (
        "<h2>How to read this</h2><p>"
        f"The reference is <b>{html.escape(ref)}</b>: each model's agreement columns compare it with "
        f"{html.escape(ref)}. "
        "Janssen and EN 1991-4 are analytic references (dashed and dotted). "
        "A model with <b>scale &lt; 1</b> was too costly for this silo and ran on a geometrically similar, smaller one "
        "(every length of the silo times the scale, the grains unchanged); its pressures in Pa are brought to "
        "this silo's A/U with its own unit weight, "
        "but compare it in the dimensionless plots, p/(γ A/U) against z/(A/U), where silos of one shape coincide. "
        "<b>rms/max</b> is the root mean square of the difference between the model's and the reference's "
        "dimensionless profile over the table's depths, divided by the reference's maximum: 0 is perfect, 0.1 is a "
        "10&nbsp;% typical misfit. <b>deep ratio</b> is the model's mean over the deepest quarter divided by the "
        "reference's: 1 is agreement at depth, above 1 the model predicts more load."
        f"{rule} A Janssen fit is reported only when it is valid; otherwise the table gives the reason. "
        "Rows marked in red are results that are not valid.</p>"
    )


def warnings_html(files):
    """The '#' lines of CSVs whose run is not valid, shown where they cannot be missed."""
    items = "".join(f"<li><b>{html.escape(f['name'])}</b>: {html.escape(w)}</li>" for f in files for w in f["warnings"])
    return f'<div class="alarm"><b>Warnings in the CSV files:</b><ul>{items}</ul></div>' if items else ""


def plots_section(layers, models, summary):
    rows = ""
    for form in ("Pa", "over_gammaR"):
        cells = "".join(profile_plot(layers, models, summary, q, title, form) for q, title in QUANTITIES)
        rows += f'<div class="plots">{cells}</div>'
    d = distribution_plot(layers)
    if d:
        rows += f'<h3>Stress distribution factors</h3><div class="plots">{d}</div>'
    return ("<h2>Profiles</h2><p>Top row: pressures in Pa against depth z (m). Bottom row: the same, "
            "dimensionless, p/(γ A/U) against z/(A/U).</p>" + rows)


def floor_section(out_dir, summary):
    """Floor maps for the models that write one; a model absent or without its file is left out."""
    maps, floors = [], []
    for model, rel, cols in (("ca", "ca/ca_floor.csv", ("x_m", "y_m", "F_x_N", "F_y_N", "F_z_N")),
                             ("deposit", "deposit/deposit_floor.csv", ("x_m", "y_m", "F_z_N"))):
        if not os.path.isfile(os.path.join(out_dir, rel)):
            continue
        floor = read_csv(out_dir, rel, cols)
        floors.append(floor)
        info = summary["models"].get(model, {})
        note = ""
        if isinstance(info.get("scale"), (int, float)) and info["scale"] < 1:
            note = (f"<p class='reason'>{model} ran at scale {fmt(float(info['scale']))}: "
                    "positions and forces are the smaller silo's.</p>")
        caption = f"<figcaption>{html.escape(rel)}</figcaption>"
        maps.append(f"<figure>{floor_plot(floor, model, info)}{caption}{note}</figure>")
    if not maps:
        return "", floors
    return '<h2>Floor loads</h2><div class="plots">' + "".join(maps) + "</div>", floors


CSS = """
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1800px; }
h1 { margin-bottom: 0.2em; } h2 { border-bottom: 1px solid #aaa; margin-top: 1.6em; }
table { border-collapse: collapse; font-size: 0.85em; margin: 0.5em 1em 0.5em 0; }
th, td { border: 1px solid #ccc; padding: 2px 6px; text-align: right; vertical-align: top; }
table.kv th { text-align: left; background: #f4f4f4; } table.kv td { text-align: left; }
caption { font-weight: bold; text-align: left; padding: 2px 0; }
table.agree th { background: #eef2f7; } table.agree tr > th:first-child { text-align: left; }
tr.invalid td, tr.invalid th { background: #fbe3e3; } tr.ref td, tr.ref th { background: #e8f4e8; }
td.reason, p.reason { text-align: left; color: #666; font-size: 0.9em; } td.origin { color: #777; }
.alarm { border: 3px solid #c00; background: #fff0f0; padding: 0.5em 1em; margin: 1em 0; font-size: 1.1em; }
.ok { color: #060; font-weight: bold; }
.row, .plots { display: flex; flex-wrap: wrap; align-items: flex-start; gap: 0.5em; }
.scroll { overflow-x: auto; } figure { margin: 0; } figcaption { font-size: 0.8em; color: #555; }
dl { display: grid; grid-template-columns: max-content auto; gap: 0.2em 1em; }
dt { font-weight: bold; } dd { margin: 0; }
"""


def build_page(out_dir):
    summary = read_summary(os.path.join(out_dir, "compare_summary.json"))
    models = ordered_models(summary)
    layers = read_csv(out_dir, "compare_layers.csv", ("z_m", "z_over_R"))
    check_layer_columns(layers, models)
    floors_html, floors = floor_section(out_dir, summary)
    geometry = summary.get("geometry") or {}
    title = f"silo compare: {geometry.get('shape', 'silo')}, reference {summary['reference_model']}"
    body = (
        f"<h1>{html.escape(title)}</h1><p>Output directory: <code>{html.escape(os.path.abspath(out_dir))}</code></p>"
        + warnings_html([layers] + floors)
        + inputs_section(summary)
        + agreement_section(summary, models)
        + reading_section(summary)
        + plots_section(layers, models, summary)
        + floors_html
    )
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>'
            f"<style>{CSS}</style></head><body>{body}</body></html>\n")


def write_atomically(path, text):
    """A temporary file beside the report, then os.replace: the report is whole or absent."""
    fd, tmp = tempfile.mkstemp(prefix=".compare_report.", suffix=".tmp", dir=os.path.dirname(os.path.abspath(path)))
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def main(argv):
    if len(argv) not in (2, 3):
        print("usage: compare_report.py OUT_DIR [REPORT.html]", file=sys.stderr)
        return 2
    out_dir = argv[1]
    report = argv[2] if len(argv) == 3 else os.path.join(out_dir, "compare_report.html")
    try:
        page = build_page(out_dir)
    except InputError as e:
        print(f"compare_report: {e}", file=sys.stderr)
        return 2
    try:
        write_atomically(report, page)
    except OSError as e:
        print(f"compare_report: cannot write {report}: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
