#!/usr/bin/python3
"""Figure of a `fe2dem macro` run, DIR/curve.png: compressive stress (-sigma along the last
axis, volume average) against the volumetric strain (the thesis's Figs. 40-42 axes), the
p-q stress path, the reaction of every displacement boundary along its components against
time, and the Newton iterations per step.  Usage: plot_macro.py DIR"""
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_dem import read  # noqa: E402


def main(d):
    c = read(os.path.join(d, "curve.csv"))
    if not c:
        sys.exit(f"{d}/curve.csv has no rows")
    # The last axis: z in 3D; y in plane strain (a 2D run has no z reaction columns).
    twod = not any(k.endswith("_fz") for k in c)
    s_axis = "syy" if twod else "szz"
    fig, ax = plt.subplots(2, 2, figsize=(10, 7.5))
    ax[0, 0].plot(c["eps_vol"], [-v / 1e6 for v in c[s_axis]])
    ax[0, 0].set_xlabel("volumetric strain 1 - V/V0")
    ax[0, 0].set_ylabel(f"-{s_axis} (MPa)")
    ax[0, 1].plot([v / 1e6 for v in c["p"]], [v / 1e6 for v in c["q"]])
    ax[0, 1].set_xlabel("p (MPa)")
    ax[0, 1].set_ylabel("q (MPa)")
    for k in c:
        if re.search(r"_f[xyz]$", k) and max(abs(v) for v in c[k]) > 0:
            ax[1, 0].plot(c["time"], c[k], label=k)
    ax[1, 0].set_xlabel("time")
    ax[1, 0].set_ylabel("reaction (N)")
    ax[1, 0].legend(fontsize=7)
    ax[1, 1].plot(c["time"], c["iterations"], ".")
    ax[1, 1].set_xlabel("time")
    ax[1, 1].set_ylabel("Newton iterations")
    for a in ax.flat:
        a.grid(alpha=0.3)
    fig.suptitle(os.path.basename(os.path.normpath(d)))
    fig.tight_layout()
    out = os.path.join(d, "curve.png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main(sys.argv[1])
