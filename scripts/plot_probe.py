#!/usr/bin/python3
"""Figure of a `fe2dem probe` run, DIR/probe.png: the stresses against the axial strain,
the p-q path, the tangent's moduli (Voigt C11..C66), and the coordination number, fabric
anisotropy and contact regimes.  Usage: plot_probe.py DIR"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_dem import read  # noqa: E402


def main(d):
    c = read(os.path.join(d, "probe.csv"))
    if not c:
        sys.exit(f"{d}/probe.csv has no rows")
    x = c["eps_axial"] if max(abs(v) for v in c["eps_axial"]) > 0 else c["F13"]
    xlabel = "axial strain 1 - F33" if x is c["eps_axial"] else "shear F13"
    fig, ax = plt.subplots(2, 2, figsize=(10, 7.5))
    for k in ("sxx", "syy", "szz", "sxz"):
        ax[0, 0].plot(x, [-v / 1e3 for v in c[k]], label=f"-{k}")
    ax[0, 0].set_xlabel(xlabel)
    ax[0, 0].set_ylabel("Cauchy stress, compression positive (kPa)")
    ax[0, 0].legend()
    ax[0, 1].plot([v / 1e3 for v in c["p"]], [v / 1e3 for v in c["q"]], marker=".")
    ax[0, 1].set_xlabel("p (kPa)")
    ax[0, 1].set_ylabel("q (kPa)")
    for k in ("C11", "C22", "C33", "C12", "C44", "C55", "C66"):
        ax[1, 0].plot(x, [v / 1e6 for v in c[k]], label=k)
    ax[1, 0].set_xlabel(xlabel)
    ax[1, 0].set_ylabel("tangent modulus (MPa)")
    ax[1, 0].legend(ncol=2, fontsize="small")
    ax[1, 1].plot(x, c["Z"], label="Z")
    ax[1, 1].plot(x, c["Z_nonrattler"], label="Z (no rattlers)")
    ax[1, 1].set_xlabel(xlabel)
    ax[1, 1].set_ylabel("coordination number")
    r = ax[1, 1].twinx()
    r.plot(x, [3 * a for a in c["fabric_zz"]], "k--", label="3 fabric_zz")
    r.plot(x, c["sliding"], "r:", label="sliding fraction")
    r.plot(x, c["loading"], "g:", label="loading fraction")
    r.set_ylabel("fabric / fractions")
    ax[1, 1].legend(loc="upper left", fontsize="small")
    r.legend(loc="lower right", fontsize="small")
    fig.tight_layout()
    out = os.path.join(d, "probe.png")
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
