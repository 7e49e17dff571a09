#!/usr/bin/python3
"""Figure of a `fe2dem compare` run, DIR/comparison.png: every model's stress against the
strain along the study's path (linear and log stress; DIR/curves.csv, the curves as
compared), the reference thicker; where the curves have a pressure, a third panel with the
stress paths (stress against pressure) and the stress ratio at the largest strain; for
load-unload cycles (`cycles:` in the study), the curves on a linear axis only, beside the
strain at each branch's end (the turning points: how much each cycle leaves).
Usage: plot_compare.py DIR"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(d):
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    curves = {}
    with open(os.path.join(d, "curves.csv")) as f:
        for r in csv.DictReader(f):
            c = curves.setdefault(r["model"], {"strain": [], "stress": [], "pressure": []})
            c["strain"].append(float(r["strain"]))
            c["stress"].append(float(r["stress_Pa"]) / 1e6)
            if r["pressure_Pa"]:
                c["pressure"].append(float(r["pressure_Pa"]) / 1e6)
    paths = any(c["pressure"] for c in curves.values())
    cycles = any("branches" in row for row in s["table"])
    # Panels: the curves; on a log stress axis (not for cycles, whose stresses span one
    # decade); the stress paths or the cycles' turning points.
    n = 1 + (not cycles) + (paths or cycles)
    fig, ax = plt.subplots(1, n, figsize=(6 * n - (n == 3), 4.8))
    curve_axes = ax[:1] if cycles else ax[:2]
    others = iter(plt.rcParams["axes.prop_cycle"].by_key()["color"])
    for row in s["table"]:
        name = row["name"]
        c = curves[name]
        ref = name == s["reference"]
        style = {"lw": 2.5 if ref else 1.2, "color": "k" if ref else next(others)}
        label = name
        if row.get("residual_strain") is not None:
            label += f" (residual {row['residual_strain']:.3f})"
        if row.get("stress_over_pressure_at_strain_max") is not None:
            label += f" (ratio {row['stress_over_pressure_at_strain_max']:.2f})"
        for a in curve_axes:
            a.plot(c["strain"], c["stress"], label=label, **style)
        if cycles:
            ends = [b["strain_to"] for b in row["branches"]]
            ax[-1].plot(range(1, len(ends) + 1), ends, "o-", **style)
        elif paths and c["pressure"]:
            ax[2].plot(c["pressure"], c["stress"], **style)
            ax[2].plot(c["pressure"][-1:], c["stress"][-1:], "o", color=style["color"])
    if not cycles:
        ax[1].set_yscale("log")
        ax[1].set_ylim(bottom=1e-3)
    for a in curve_axes:
        a.set_xlabel(s.get("x_label", "strain"))
        a.set_ylabel("stress, compression positive (MPa)")
    if cycles:
        ax[-1].set_xlabel("branch (odd: loading, even: unloading)")
        ax[-1].set_ylabel("strain at the branch's end")
        ax[-1].set_title("turning points (DIR/comparison_branches.csv)", fontsize=10)
    elif paths:
        ax[2].set_xlabel("pressure p (MPa)")
        ax[2].set_ylabel("stress (MPa)")
        ax[2].set_title("stress paths (dot: the largest strain)", fontsize=10)
    ax[0].set_title(s["title"], fontsize=10)
    ax[0].legend(fontsize="small")
    fig.tight_layout()
    out = os.path.join(d, "comparison.png")
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
