#!/usr/bin/python3
"""Figure of a `fe2dem compare` run, DIR/comparison.png: every model's stress against the
strain along the study's path (linear and log stress; DIR/curves.csv, the curves as
compared), the reference thicker; where the curves have a pressure, a third panel with the
stress paths (stress against pressure) and the stress ratio at the largest strain.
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
    fig, ax = plt.subplots(1, 3 if paths else 2, figsize=(17 if paths else 12, 4.8))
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
        for a in ax[:2]:
            a.plot(c["strain"], c["stress"], label=label, **style)
        if paths and c["pressure"]:
            ax[2].plot(c["pressure"], c["stress"], **style)
            ax[2].plot(c["pressure"][-1:], c["stress"][-1:], "o", color=style["color"])
    ax[1].set_yscale("log")
    ax[1].set_ylim(bottom=1e-3)
    for a in ax[:2]:
        a.set_xlabel(s.get("x_label", "strain"))
        a.set_ylabel("stress, compression positive (MPa)")
    if paths:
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
