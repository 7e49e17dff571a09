#!/usr/bin/python3
"""Collects bench/fe2/run's cases into WORK/results.json and draws
docs/figures/fe2_newton.png (residual histories per tangent) and
docs/figures/fe2_compaction.png (one-element FE2 compaction against the walled one).
Usage: figures.py WORK_DIR FIGURE_DIR"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    return json.load(open(path)) if os.path.exists(path) else None


def table(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main(work, figdir):
    res = {}
    probe = load(os.path.join(work, "probe", "summary.json"))
    if probe:
        checks = table(os.path.join(work, "probe", "tangent_check.csv"))
        res["tangent"] = {
            "particles": probe["particles"],
            "checks": [{k: float(v) for k, v in c.items()} for c in checks],
            "condensed_over_fd_cost": max(float(c["condensed_s"]) / float(c["fd_s"]) for c in checks),
        }
        res["evaluations"] = probe["trials"]

    newton = {}
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for t, style in (("condensed", "o-"), ("finite_difference", "s--"), ("affine", "^:")):
        d = os.path.join(work, "newton_" + t)
        s = load(os.path.join(d, "summary.json"))
        if s is None:
            newton[t] = {"converged": False}
            continue
        rows = table(os.path.join(d, "newton.csv"))
        its = {}
        for r in rows:
            its.setdefault(int(r["step"]), []).append(float(r["residual_norm"]))
        newton[t] = {"converged": True, "iterations_per_step": [len(v) - 1 for _, v in sorted(its.items())],
                     "wall_s": s["timing_s"]["wall"]}
        x = 0
        for k, (step, h) in enumerate(sorted(its.items())):
            ax.semilogy(range(x, x + len(h)), h, style, color="C%d" % ["condensed", "finite_difference", "affine"].index(t),
                        label=t.replace("_", " ") if k == 0 else None, ms=3)
            x += len(h)
    res["newton"] = newton
    ax.set_xlabel("Newton iteration (steps one after another)")
    ax.set_ylabel("residual norm (N)")
    ax.set_title("One-element FE2 triaxial, 100-particle stick RVEs\n2 loading + 2 unloading steps")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "fe2_newton.png"), dpi=120)
    plt.close(fig)

    sc = [load(os.path.join(work, "scaling_np%d" % n, "summary.json")) for n in (1, 2)]
    if all(sc):
        w1, w2 = sc[0]["timing_s"]["wall"], sc[1]["timing_s"]["wall"]
        res["scaling"] = {"wall_np1_s": w1, "wall_np2_s": w2, "efficiency": w1 / (2 * w2),
                          "newton_iterations": [x["steps"]["newton_iterations"] for x in sc],
                          "material_max_rank_s": sc[1]["timing_s"]["material_max_rank"],
                          "material_min_rank_s": sc[1]["timing_s"]["material_min_rank"]}

    fe2 = load(os.path.join(work, "compaction_fe2", "summary.json"))
    walls = load(os.path.join(work, "compaction_walls", "summary.json"))
    if fe2 and walls:
        res["compaction"] = {"fe2_wall_s": fe2["timing_s"]["wall"], "fe2_steps": fe2["steps"],
                             "fe2_final": fe2["final"], "walls_elapsed_s": walls["elapsed_s"]}
        c = table(os.path.join(work, "compaction_fe2", "curve.csv"))
        ev = [float(r["eps_vol"]) for r in c]
        nu0 = load(os.path.join(work, "sample500", "summary.json"))["final"]["volume_fraction"]
        nu = [nu0 / (1 - e) for e in ev]  # the RVE sample's, whatever the deck states
        szz = [max(-float(r["szz"]), 1.0) for r in c]
        w = [r for r in table(os.path.join(work, "compaction_walls", "compaction.csv"))
             if float(r["unloading"]) == 0]  # the loading branch
        ev_w = [float(r["volumetric_strain"]) for r in w]
        nu_w = [0.5 * (float(r["volume_fraction_bottom_half"]) + float(r["volume_fraction_top_half"])) for r in w]
        fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), sharey=True)
        for ax, x, xw, lab in ((axes[0], ev, ev_w, "volumetric strain"), (axes[1], nu, nu_w, "volume fraction")):
            ax.semilogy(x, szz, "o-", ms=3, label="FE2 element, periodic RVEs (no walls)")
            for k, name in (("stress_top_Pa", "walls: top platen"), ("stress_bottom_Pa", "walls: bottom platen")):
                ax.semilogy(xw, [max(float(r[k]), 1.0) for r in w], label=name)
            ax.set_xlabel(lab)
        axes[0].set_ylabel("axial stress (Pa)")
        axes[0].legend()
        fig.suptitle("Uniaxial compaction of the same 500 particles: periodic RVE vs walls")
        fig.tight_layout()
        fig.savefig(os.path.join(figdir, "fe2_compaction.png"), dpi=120)
        plt.close(fig)
        # Stresses at matching volumetric strains (the walled run's rows nearest to the FE2 steps).
        res["compaction"]["at_eps_vol"] = [
            {"eps_vol": e, "fe2_Pa": s_, "walls_top_Pa": float(w[j]["stress_top_Pa"]),
             "walls_bottom_Pa": float(w[j]["stress_bottom_Pa"]), "nu_fe2": n, "nu_walls": nu_w[j]}
            for e, s_, n in zip(ev, szz, nu) if e > 0
            for j in [min(range(len(ev_w)), key=lambda i: abs(ev_w[i] - e))]]
    json.dump(res, open(os.path.join(work, "results.json"), "w"), indent=1)
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
