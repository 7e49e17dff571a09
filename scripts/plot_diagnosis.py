#!/usr/bin/python3
"""Figures of a `fe2dem diagnose` run: DIR/curves.png (measured stress against strain per
test and platen, with the baseline and the extended model; held-out points open) and
DIR/residuals.png (baseline and extended residuals ln(model/measured) against strain,
stress level, strain rate, height/diameter and temperature).  Usage: plot_diagnosis.py DIR"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main(d):
    curves = rows(os.path.join(d, "curves.csv"))
    if not curves:
        sys.exit(f"{d}/curves.csv has no rows")
    tests = list(dict.fromkeys(r["test"] for r in curves))
    n = len(tests)
    cols = min(n, 3)
    fig, ax = plt.subplots((n + cols - 1) // cols, cols, figsize=(4.5 * cols, 3.8 * ((n + cols - 1) // cols)),
                           squeeze=False)
    for k, t in enumerate(tests):
        a = ax[k // cols][k % cols]
        for platen, colour in (("top", "C0"), ("bottom", "C1")):
            rs = [r for r in curves if r["test"] == t and r["platen"] == platen]
            if not rs:
                continue
            for branch, ls in (("loading", "-"), ("unloading", "--")):
                b = [r for r in rs if r["branch"] == branch]
                if not b:
                    continue
                e = [float(r["strain"]) for r in b]
                fit = [r for r in b if r["heldout"] == "0"]
                held = [r for r in b if r["heldout"] == "1"]
                a.plot([float(r["strain"]) for r in fit], [float(r["measured_Pa"]) / 1e6 for r in fit], ".",
                       color=colour, ms=4, label=f"measured {platen}" if branch == "loading" else None)
                a.plot([float(r["strain"]) for r in held], [float(r["measured_Pa"]) / 1e6 for r in held], "o",
                       mfc="none", color=colour, ms=5, label="held out" if branch == "loading" and platen == "top" else None)
                a.plot(e, [float(r["baseline_Pa"]) / 1e6 for r in b], ls, color="0.5", lw=1,
                       label="baseline" if branch == "loading" and platen == "top" else None)
                a.plot(e, [float(r["extended_Pa"]) / 1e6 for r in b], ls, color="k", lw=1.2,
                       label="extended" if branch == "loading" and platen == "top" else None)
        a.set_title(t)
        a.set_xlabel("volumetric strain")
        a.set_ylabel("stress (MPa)")
        a.legend(fontsize=7)
    for k in range(n, len(ax) * cols):
        ax[k // cols][k % cols].axis("off")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "curves.png"), dpi=110)

    res = rows(os.path.join(d, "residuals.csv"))
    covs = [("strain", "strain", False), ("stress_Pa", "measured stress (Pa)", True),
            ("strain_rate_per_s", "strain rate (1/s)", True), ("height_over_diameter", "l0 / D", False),
            ("temperature_C", "temperature (C)", False)]
    covs = [c for c in covs if len({r[c[0]] for r in res}) > 1]
    fig, ax = plt.subplots(1, len(covs), figsize=(3.6 * len(covs), 3.4), squeeze=False)
    for a, (key, label, logx) in zip(ax[0], covs):
        for col, name, colour in (("r_baseline", "baseline", "0.5"), ("r_extended", "extended", "k")):
            xs = [float(r[key]) for r in res]
            ys = [100 * (math.exp(float(r[col])) - 1) for r in res]
            a.plot(xs, ys, ".", ms=3, color=colour, label=name)
        a.axhline(0, color="C3", lw=0.8)
        if logx:
            a.set_xscale("log")
        a.set_xlabel(label)
        a.set_ylabel("model / measured - 1 (%)")
    ax[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "residuals.png"), dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
