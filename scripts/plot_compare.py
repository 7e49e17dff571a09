#!/usr/bin/python3
"""Figure of a `fe2dem compare` run, DIR/comparison.png: every model's stress against the
strain along the study's path (linear and log stress), the reference thicker.
Usage: plot_compare.py DIR"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_dem import read  # noqa: E402


def main(d):
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.8))
    for m, row in zip(s["models"], s["table"]):
        c = read(os.path.join(d, m["folder"], m["curve"]["file"]))
        cols = m["curve"]["stress"]
        stress = [m["curve"]["scale"] * sum(c[k][i] for k in cols) / len(cols) for i in range(len(c[cols[0]]))]
        ref = m["name"] == s["reference"]
        label = m["name"]
        if row.get("residual_strain") is not None:
            label += f" (residual {row['residual_strain']:.3f})"
        for a in ax:
            a.plot([m["curve"].get("strain_scale", 1) * e for e in c[m["curve"]["strain"]]], [v / 1e6 for v in stress],
                   lw=2.5 if ref else 1.2,
                   color="k" if ref else None, label=label)
    ax[1].set_yscale("log")
    ax[1].set_ylim(bottom=1e-3)
    for a in ax:
        a.set_xlabel("strain")
        a.set_ylabel("stress, compression positive (MPa)")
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
