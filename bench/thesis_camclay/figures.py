#!/usr/bin/python3
"""Figures and numbers of bench/thesis_camclay/run: the compressive stress -szz against
the volumetric strain for each sweep (one panel per parameter, as Figs. 40-42), with the
DEM compaction (k1 = 30e5 N/m, mu = 0.1) of bench/thesis_lab when present.
Usage: figures.py WORK_DIR THESIS_LAB_DIR FIGURE_DIR"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    head = rows[0]
    return {h: [float(r[i]) for r in rows[1:]] for i, h in enumerate(head)}


def at(xs, ys, x0, loading=True):
    """y at x0 on the loading branch (first crossing)."""
    for i in range(1, len(xs)):
        if xs[i - 1] <= x0 <= xs[i] and xs[i] > xs[i - 1]:
            return ys[i - 1] + (ys[i] - ys[i - 1]) * (x0 - xs[i - 1]) / (xs[i] - xs[i - 1])
    return None


def main(work, lab, figdir):
    dem_path = os.path.join(lab, "compaction_k1_mu", "cases", "k1=30_mu=0.1", "compaction.csv")
    dem = read(dem_path) if os.path.exists(dem_path) else None
    results = {"sweeps": {}, "dem": None, "own_hardening": {}}
    strains = [0.05, 0.1, 0.15, 0.2]
    if dem:
        x, y = dem["volumetric_strain"], dem["stress_bottom_Pa"]
        yt = dem["stress_top_Pa"]
        results["dem"] = {f"stress_bottom_at_{e}": at(x, y, e) for e in strains}
        results["dem"].update({f"stress_top_at_{e}": at(x, yt, e) for e in strains})
    fig, axes = plt.subplots(2, 2, figsize=(11, 8.5))
    titles = {"m": "M (beta = K = 1)", "beta": "beta (M = K = 1)", "k": "K (M = beta = 1)", "e": "E (M = beta = K = 1)"}
    for ax, p in zip(axes.flat, ["m", "beta", "k", "e"]):
        d = os.path.join(work, p)
        s = json.load(open(os.path.join(d, "summary.json")))
        res = []
        for c in s["cases"]:
            cur = read(os.path.join(d, "cases", c["name"], "curve.csv"))
            x, y = cur["eps_vol"], [-v for v in cur["szz"]]
            ax.plot(x, [v / 1e6 for v in y], lw=1.3, label=", ".join(f"{k} = {v:g}" for k, v in c["parameters"].items()))
            r = {"parameters": c["parameters"], "peak_stress_Pa": c["values"]["peak_stress_Pa"],
                 "residual_strain": c["values"]["residual_strain"]}
            r.update({f"stress_at_{e}": at(x, y, e) for e in strains})
            res.append(r)
        results["sweeps"][p] = res
        if dem:
            ax.plot(dem["volumetric_strain"], [v / 1e6 for v in dem["stress_bottom_Pa"]], color="0.5", lw=1,
                    label="DEM k1 = 30e5, mu = 0.1 (bottom wall)")
        ax.set_title(titles[p])
        ax.set_xlabel("volumetric strain")
        ax.set_ylabel("compressive stress -sigma_zz (MPa)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("Cam Clay one-element uniaxial compaction, Table 7 hardening (thesis section 6.4)")
    fig.tight_layout()
    os.makedirs(figdir, exist_ok=True)
    out = os.path.join(figdir, "camclay_study.png")
    fig.savefig(out, dpi=100)
    print(out)
    for M in ("0.6", "1.0"):
        p = os.path.join(work, f"own_hardening_M{M}", "curve.csv")
        if os.path.exists(p):
            cur = read(p)
            x, y = cur["eps_vol"], [-v for v in cur["szz"]]
            results["own_hardening"][M] = {f"stress_at_{e}": at(x, y, e) for e in strains}
    json.dump(results, open(os.path.join(work, "results.json"), "w"), indent=1)
    print(json.dumps(results, indent=1))


if __name__ == "__main__":
    main(*sys.argv[1:4])
