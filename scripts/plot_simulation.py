#!/usr/bin/env python3
"""Plot a simulation/optimization time history CSV (in the style of the hybrid-shooting paper, figs 5-10).

Usage:
  plot_simulation.py CSV OUTDIR [--title TEXT] [--bounds BOUNDS.json] [--prefix NAME]

CSV: comma-separated, one header row, columns named <quantity>_<unit>; time_s is required. Known columns
(see the panel tables below) are plotted when present; missing ones are skipped silently, unknown
ones ignored. Units: _m m, _mps m/s, _deg deg, _degps deg/s, _pct %, _Nm N m, _rpm rpm,
_W plotted in kW (/1000, with a hp axis on the right), _N plotted in kN (/1000). VZ_mps is NED (positive down).

Writes into OUTDIR (created if missing) PREFIX_states.png, PREFIX_controls.png and PREFIX_rotor.png
(PREFIX defaults to "simulation"), printing "wrote PATH" for each. A figure none of whose columns are
present is not written (a note goes to stderr).

BOUNDS.json (optional), values in the CSV's own units, null = unbounded:
  {"COLUMN": [lo, hi]}                                      path bounds: red dashed horizontal lines
  {"COLUMN": {"path": [lo, hi], "terminal": [lo, hi]}}      terminal bounds: red segment/marker at the final time
  {"events": [{"time_s": t, "label": "engine failure"}]}    vertical dotted lines on every panel
Errors (missing/empty CSV, no time_s column, non-numeric cell, bad bounds file) -> message on stderr, exit 2.
"""
import argparse
import csv
import json
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["axes.prop_cycle"] = matplotlib.cycler(color=[  # tab10 without red: red is for bounds
    "#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"])
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.transforms import blended_transform_factory  # noqa: E402

UNITS = {"s": ("s", 1.0), "m": ("m", 1.0), "mps": ("m/s", 1.0), "deg": ("deg", 1.0), "degps": ("deg/s", 1.0),
         "pct": ("%", 1.0), "Nm": ("N m", 1.0), "W": ("kW", 1e-3), "N": ("kN", 1e-3), "rpm": ("rpm", 1.0)}
KW_PER_HP = 0.745699872

# Each figure is a list of panels: (axis name, [(column, legend label), ...]).
STATES = [
    ("height H", [("H_m", "H")]),
    ("ground speed", [("U_mps", "U (forward)"), ("V_mps", "V (lateral)"), ("VZ_mps", "VZ (down +)"),
                      ("ground_speed_mps", "|U, V| (horizontal)")]),
    ("body velocity", [("u_mps", "u"), ("v_mps", "v"), ("w_mps", "w")]),
    ("attitude", [("theta_deg", "θ (pitch)"), ("phi_deg", "φ (roll)"), ("psi_deg", "ψ (yaw)")]),
    ("body rate", [("p_degps", "p"), ("q_degps", "q"), ("r_degps", "r")]),
    ("rotor speed NR", [("NR_pct", "NR")]),
]
CONTROLS = [
    ("collective", [("collective_pct", "collective")]),
    ("longitudinal", [("longitudinal_pct", "longitudinal")]),
    ("lateral", [("lateral_pct", "lateral")]),
    ("pedal", [("pedal_pct", "pedal")]),
    ("nacelle", [("nacelle_deg", "nacelle")]),
    ("blade θ0", [("theta0_right_deg", "right"), ("theta0_left_deg", "left")]),
    ("blade cyclic θ1c, θ1s", [("theta1c_right_deg", "θ1c right"), ("theta1c_left_deg", "θ1c left"),
                      ("theta1s_right_deg", "θ1s right"), ("theta1s_left_deg", "θ1s left")]),
]
ROTOR = [
    ("rotor speed", [("rotor_speed_right_rpm", "right"), ("rotor_speed_left_rpm", "left")]),
    ("torque", [("torque_right_Nm", "rotor right"), ("torque_left_Nm", "rotor left"), ("torque_Nm", "rotor total"),
                ("engine_torque_right_Nm", "engine right"), ("engine_torque_left_Nm", "engine left"),
                ("available_torque_Nm", "available")]),
    ("shaft power", [("power_right_W", "rotor right"), ("power_left_W", "rotor left"), ("power_W", "rotor total"),
                     ("engine_power_W", "engine")]),
    ("thrust", [("thrust_right_N", "right"), ("thrust_left_N", "left")]),
    ("inflow", [("inflow_right_mps", "right"), ("inflow_left_mps", "left")]),
]
FIGURES = [("states", STATES), ("controls", CONTROLS), ("rotor", ROTOR)]


def fail(msg):
    print(f"plot_simulation.py: error: {msg}", file=sys.stderr)
    sys.exit(2)


def unit_of(column):
    return UNITS.get(column.rsplit("_", 1)[-1], ("", 1.0))


def read_csv(path):
    """Returns {column: np.array}; exits with status 2 on any problem."""
    try:
        with open(path, newline="", encoding="utf-8-sig") as f:
            reader = csv.reader(f)
            header, rows = None, []
            for row in reader:
                if not any(cell.strip() for cell in row):
                    continue  # blank line
                if header is None:
                    header = [name.strip() for name in row]
                    continue
                if len(row) != len(header):
                    fail(f"{path}: line {reader.line_num}: {len(row)} fields, header has {len(header)}")
                values = []
                for name, cell in zip(header, row):
                    try:
                        values.append(float(cell))
                    except ValueError:
                        fail(f"{path}: line {reader.line_num} (data row {len(rows) + 1}), "
                             f"column '{name}': non-numeric value {cell!r}")
                rows.append(values)
    except (OSError, UnicodeDecodeError) as e:
        fail(f"{path}: cannot read: {getattr(e, 'strerror', None) or e}")
    if header is None:
        fail(f"{path}: empty file (no header row)")
    if "time_s" not in header:
        fail(f"{path}: no time_s column (header: {', '.join(header)})")
    if not rows:
        fail(f"{path}: no data rows")
    table = np.array(rows)
    return {name: table[:, i] for i, name in enumerate(header)}


def pair(value, where):
    if value is None:
        return None
    if not (isinstance(value, list) and len(value) == 2 and
            all(v is None or isinstance(v, (int, float)) for v in value)):
        fail(f"{where}: expected [lo, hi] with numbers or null, got {value!r}")
    return value


def read_bounds(path):
    """Returns ({column: {"path": [lo, hi] | None, "terminal": ...}}, [(time, label), ...])."""
    try:
        with open(path) as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: cannot read bounds: {getattr(e, 'strerror', None) or e}")
    if not isinstance(doc, dict):
        fail(f"{path}: top level must be an object")
    events = []
    for i, ev in enumerate(doc.pop("events", None) or []):
        if not isinstance(ev, dict) or not isinstance(ev.get("time_s"), (int, float)):
            fail(f"{path}: events[{i}] needs a numeric time_s")
        events.append((float(ev["time_s"]), str(ev.get("label", ""))))
    bounds = {}
    for col, spec in doc.items():
        if isinstance(spec, dict):
            bounds[col] = {k: pair(spec.get(k), f"{path}: {col}.{k}") for k in ("path", "terminal")}
        else:
            bounds[col] = {"path": pair(spec, f"{path}: {col}"), "terminal": None}
    return bounds, events


def draw_bounds(ax, spec, scale, t_end):
    red = dict(color="red", lw=1.0)
    lo, hi = spec["path"] or (None, None)
    for k, v in enumerate(b for b in (lo, hi) if b is not None):
        ax.axhline(v * scale, ls="--", label="path bound" if k == 0 else None, **red)
    if spec["terminal"]:
        lo, hi = (None if v is None else v * scale for v in spec["terminal"])
        kw = dict(clip_on=False, zorder=5, label="terminal bound", ms=9, mew=2, **red)
        if lo is not None and lo == hi:
            ax.plot([t_end], [lo], marker="D", mfc="none", **kw)
        elif lo is not None and hi is not None:
            ax.plot([t_end, t_end], [lo, hi], marker="_", **kw)
        elif lo is not None or hi is not None:
            ax.plot([t_end], [hi if lo is None else lo], marker="^" if hi is None else "v", **kw)


def plot_figure(name, panels, data, bounds, events, title, path):
    present = [(label, [(c, lbl) for c, lbl in cols if c in data]) for label, cols in panels]
    present = [p for p in present if p[1]]
    if not present:
        print(f"plot_simulation.py: note: no {name} columns in the CSV, {os.path.basename(path)} not written",
              file=sys.stderr)
        return False
    t = data["time_s"]
    fig, axes = plt.subplots(len(present), 1, sharex=True, squeeze=False,
                             figsize=(8.5, min(11.0, 2.0 + 1.5 * len(present))))
    axes = axes[:, 0]
    for ax, (label, cols) in zip(axes, present):
        unit, scale = unit_of(cols[0][0])
        for col, lbl in cols:
            style = dict(ls="--" if "_left" in col else "-")
            if col.startswith("available"):
                style = dict(color="k", ls="-.")  # a limit, not a rotor quantity
            ax.plot(t, data[col] * scale, lw=1.4, label=lbl, **style)
        for col, _ in cols:
            if col in bounds:
                draw_bounds(ax, bounds[col], scale, t[-1])
        ax.set_ylabel(f"{label}, {unit}")
        ax.grid(True, alpha=0.4)
        if unit == "kW":
            ax.secondary_yaxis("right", functions=(lambda p: p / KW_PER_HP, lambda p: p * KW_PER_HP)).set_ylabel("hp")
        for te, _ in events:
            ax.axvline(te, color="0.3", ls=":", lw=1.2)
        entries = dict(zip(*reversed(ax.get_legend_handles_labels())))  # label -> handle, deduplicated
        if len(entries) > 1:
            ax.legend(entries.values(), entries.keys(), fontsize=7, loc="best", ncol=2 if len(entries) > 4 else 1)
    trans = blended_transform_factory(axes[0].transData, axes[0].transAxes)
    for te, text in events:
        axes[0].text(te, 0.97, f" {text}", transform=trans, rotation=90, va="top", ha="left", fontsize=7, color="0.3",
                     bbox=dict(fc="white", ec="none", alpha=0.7, pad=1))
    axes[-1].set_xlabel("time, s")
    fig.suptitle(f"{title}: {name}" if title else name)
    fig.align_ylabels(axes)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def main():
    ap = argparse.ArgumentParser(description="Plot a proprotor simulation/optimization time history CSV.")
    ap.add_argument("csv", metavar="CSV")
    ap.add_argument("outdir", metavar="OUTDIR")
    ap.add_argument("--title", default="")
    ap.add_argument("--bounds", metavar="BOUNDS.json")
    ap.add_argument("--prefix", default="simulation", metavar="NAME")
    args = ap.parse_args()
    data = read_csv(args.csv)
    bounds, events = read_bounds(args.bounds) if args.bounds else ({}, [])
    plotted = {c for _, panels in FIGURES for _, cols in panels for c, _ in cols if c in data}
    for col in bounds:
        if col not in plotted:
            print(f"plot_simulation.py: note: bound on '{col}' not drawn (column not plotted)", file=sys.stderr)
    os.makedirs(args.outdir, exist_ok=True)
    for name, panels in FIGURES:
        path = os.path.join(args.outdir, f"{args.prefix}_{name}.png")
        if plot_figure(name, panels, data, bounds, events, args.title, path):
            print(f"wrote {path}")


if __name__ == "__main__":
    main()
