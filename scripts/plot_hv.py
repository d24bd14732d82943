#!/usr/bin/env python3
"""H-V diagram from a `proprotor hv` hv.csv (paper figures 3-4).

  plot_hv.py HV.csv OUT.png [--title TEXT]

Draws, against the initial forward speed (kt), the lower branch (branch "lower") and the upper
branch (branch "upper": the higher of RTO upper and CTO) as H(0) in m and ft, helicopter mode
solid and DNAC dashed, through the converged points; points stopped by their time or iteration
limit or interrupted (not converged, their H(0) not the branch's) as hollow markers (for the upper
branch, until it has a row at that speed, its candidates upper_rto and upper_cto so stopped). Converged points
that end on their file's H(0) or T_f bound (column on_bound) are the box's, not the branch's: drawn as
triangles (pointing up on the lower branch: it is at or above), outside the curves; an upper point on
H0_min only is on the curve: in a sweep that bound is the lower branch, where the branches meet.
The avoid region between the converged branches is shaded. The speed axis spans every row of the file.
Errors (missing file, bad header) -> message on stderr, exit 2.
"""
import argparse
import csv
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

FT = 0.3048


def fail(msg):
    print(f"plot_hv.py: {msg}", file=sys.stderr)
    sys.exit(2)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    try:
        with open(a.csv, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"{a.csv}: {e.strerror}")
    need = {"speed_kt", "branch", "dnac", "status", "H0_m"}
    if rows and not need <= set(rows[0]):
        fail(f"{a.csv}: expected columns {sorted(need)}")
    # A rerun appends a point's new row: the last one of each speed, branch and mode holds, as in the sweep.
    rows = list({(float(r["speed_kt"]), r["branch"], r["dnac"]): r for r in rows}.values())
    fig, ax = plt.subplots(figsize=(7, 5))
    colors = {"lower": "tab:blue", "upper": "tab:orange"}
    for dnac, style, label in (("0", "-", "helicopter mode"), ("1", "--", "DNAC")):
        curves = {}
        for branch in ("lower", "upper"):
            def box(r):  # on a bound of the file's box, not at the branch
                meets = {"H0_min"} if branch == "upper" else set()
                return bool(set(filter(None, (r.get("on_bound") or "").split(";"))) - meets)

            def points(statuses, on_bound=False, branches=(branch,)):
                return sorted((float(r["speed_kt"]), float(r["H0_m"])) for r in rows
                              if r["branch"] in branches and r["dnac"] == dnac and r["status"] in statuses
                              and box(r) == on_bound)
            pts = points(("converged", "acceptable"))
            if pts:
                curves[branch] = pts
                ax.plot([p[0] for p in pts], [p[1] for p in pts], style, marker="o", color=colors[branch],
                        label=f"{branch} branch, {label}")
            # No "upper" row until both candidates finish: the upper branch's are its stopped candidates.
            open_pts = points(("time_limit", "iteration_limit", "interrupted"),
                              branches=("upper_rto", "upper_cto") if branch == "upper" else (branch,))
            open_pts = [p for p in open_pts if p[0] not in {q[0] for q in pts}]
            if open_pts:
                ax.plot([p[0] for p in open_pts], [p[1] for p in open_pts], linestyle="none", marker="o",
                        mfc="none", color=colors[branch], label=f"{branch}, {label}: not converged (stopped early)")
            box_pts = points(("converged", "acceptable"), on_bound=True)
            if box_pts:
                ax.plot([p[0] for p in box_pts], [p[1] for p in box_pts], linestyle="none",
                        marker="^" if branch == "lower" else "v", color=colors[branch],
                        label=f"{branch}, {label}: on the file's H(0)/T_f bound (a limit)")
        if "lower" in curves and "upper" in curves:
            lo, up = dict(curves["lower"]), dict(curves["upper"])
            v = sorted(set(lo) & set(up))
            ax.fill_between(v, [lo[x] for x in v], [up[x] for x in v], color="0.85" if dnac == "0" else "0.92",
                            zorder=0)
    speeds = [float(r["speed_kt"]) for r in rows]
    if speeds:
        pad = max(1.0, 0.05 * (max(speeds) - min(speeds)))
        ax.set_xlim(min(speeds) - pad, max(speeds) + pad)
    ax.set_xlabel("initial forward speed, kt")
    ax.set_ylabel("initial height H(0), m")
    sec = ax.secondary_yaxis("right", functions=(lambda m: m / FT, lambda ft: ft * FT))
    sec.set_ylabel("ft")
    ax.grid(True, alpha=0.3)
    ax.set_ylim(0, 1.25 * ax.get_ylim()[1])  # room for the legend above the curves
    if ax.get_legend_handles_labels()[0]:
        ax.legend()
    ax.set_title(a.title or "H-V diagram")
    fig.tight_layout()
    fig.savefig(a.png, dpi=120)


if __name__ == "__main__":
    main()
