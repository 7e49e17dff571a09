#!/usr/bin/python3
"""The figure of a parameter sweep: one curve per case from the file, x and y columns
named in the sweep's plot block (DIR/summary.json), optionally multiplied by scale_x and
scale_y (e.g. -1 for compression-positive stress), written to DIR/sweep.png.
Usage: scripts/plot_sweep.py DIR"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_dem import read  # noqa: E402


def label(params):
    return ", ".join(f"{k} = {v}" for k, v in params.items())


def main(d):
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    plot = s.get("plot")
    if not plot:
        print(f"{d}: the sweep has no plot block")
        return
    fig, ax = plt.subplots(figsize=(7, 5))
    for c in s["cases"]:
        path = os.path.join(d, "cases", c["name"], plot["file"])
        if c["exit_status"] != 0 or not os.path.exists(path):
            continue
        cols = read(path)
        sx, sy = float(plot.get("scale_x", 1)), float(plot.get("scale_y", 1))
        ax.plot([sx * v for v in cols[plot["x"]]], [sy * v for v in cols[plot["y"]]], lw=1.2,
                label=label(c["parameters"]))
    ax.set_xlabel(plot["x"] + (f" x {plot['scale_x']}" if "scale_x" in plot else ""))
    ax.set_ylabel(plot["y"] + (f" x {plot['scale_y']}" if "scale_y" in plot else ""))
    if plot.get("logy") == "true":
        ax.set_yscale("symlog", linthresh=1e3)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    ax.set_title(os.path.basename(s["sweep_file"]))
    fig.tight_layout()
    out = os.path.join(d, "sweep.png")
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main(sys.argv[1])
