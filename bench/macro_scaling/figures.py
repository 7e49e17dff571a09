#!/usr/bin/python3
"""Collects bench/macro_scaling/run's cases into WORK/results.json and draws the time per
Newton iteration against the number of elements (docs/figures/macro_scaling.png).
Usage: figures.py WORK_DIR FIGURE_DIR"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(work, figdir):
    rows = []
    for name in sorted(os.listdir(work)):
        p = os.path.join(work, name, "summary.json")
        if not os.path.exists(p):
            continue
        s = json.load(open(p))
        its = s["steps"]["newton_iterations"]
        t = s["timing_s"]
        if "material_rank0" not in t:  # a summary from before the split: rerun the case
            print(f"{name}: no material timing, skipped")
            continue
        rows.append({
            "case": name, "cells": s["mesh"]["cells"], "dofs": s["mesh"]["dofs"],
            "ranks": s["mesh"]["ranks"], "linear_solver": s["linear_solver"],
            "newton_iterations": its, "linear_iterations": t["linear_iterations"],
            "snes_s_per_iteration": t["snes_rank0"] / its,
            "material_s_per_iteration": t["material_max_rank"] / its,
            "assembly_s_per_iteration": t["assembly_max_rank"] / its,
            "solve_s_per_iteration": (t["snes_rank0"] - t["material_rank0"] - t["assembly_rank0"]) / its,
            "material_balance_min_over_max": t["material_min_rank"] / t["material_max_rank"],
            "wall_s": t["wall"],
        })
    json.dump(rows, open(os.path.join(work, "results.json"), "w"), indent=1)
    for r in rows:
        print(f"{r['case']:16s} {r['cells']:7d} cells {r['dofs']:7d} dofs {r['ranks']} rank(s) "
              f"{r['linear_solver']:22s} {r['newton_iterations']:3d} its  "
              f"material {r['material_s_per_iteration']:.3g} assembly {r['assembly_s_per_iteration']:.3g} "
              f"solve {r['solve_s_per_iteration']:.3g} total {r['snes_s_per_iteration']:.3g} s/it  "
              f"wall {r['wall_s']:.1f} s")
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for np_ in (1, 2):
        sel = sorted((r for r in rows if r["ranks"] == np_ and "mumps" not in r["case"]), key=lambda r: r["cells"])
        if not sel:
            continue
        x = [r["cells"] for r in sel]
        ax.loglog(x, [r["snes_s_per_iteration"] for r in sel], "o-", label=f"total, {np_} rank(s)")
        ax.loglog(x, [r["material_s_per_iteration"] for r in sel], "^:", label=f"material points, {np_} rank(s)")
        ax.loglog(x, [r["solve_s_per_iteration"] for r in sel], "s--", label=f"linear solve, {np_} rank(s)")
    if rows:
        x0 = min(r["cells"] for r in rows)
        a0 = min(r["snes_s_per_iteration"] for r in rows if r["cells"] == x0)
        ax.loglog([x0, 100 * x0], [a0, 100 * a0], "k:", lw=0.8, label="linear growth")
    ax.set_xlabel("hexahedra")
    ax.set_ylabel("seconds per Newton iteration")
    ax.set_title("fe2dem macro: Cam Clay compaction, cost per Newton iteration")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(figdir, exist_ok=True)
    out = os.path.join(figdir, "macro_scaling.png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
