#!/usr/bin/python3
"""Figures and the numbers of docs/thesis-reproduction.md from a bench/thesis_lab run.
Usage: figures.py WORK_DIR FIGURE_DIR   (writes FIGURE_DIR/*.png and WORK_DIR/results.json;
parts not run are skipped)."""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "..", "data", "thesis")


def columns(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    head, body = rows[0], rows[1:]
    out = {}
    for i, k in enumerate(head):
        vals = []
        for r in body:
            try:
                vals.append(float(r[i]))
            except (ValueError, IndexError):
                vals.append(r[i] if i < len(r) else math.nan)
        out[k] = vals
    return out


def sweep(work, name):
    p = os.path.join(work, name, "summary.json")
    if not os.path.exists(p):
        return None
    with open(p) as f:
        return json.load(f)


def case_file(work, name, case, file):
    return os.path.join(work, name, "cases", case["name"], file)


def save(fig, figdir, name):
    fig.tight_layout()
    path = os.path.join(figdir, name)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(path)


def table5(work, figdir, res):
    s = sweep(work, "table5")
    if not s:
        return
    t5 = columns(os.path.join(DATA, "table5_preparation_results.csv"))
    methods = {"prep_swelling1": "swelling1", "prep_swelling2": "swelling2", "prep_pressure_control": "pressure_control"}
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    rows = []
    for deck, m in methods.items():
        cs = sorted((c for c in s["cases"] if c["parameters"]["method"] == deck), key=lambda c: c["parameters"]["k1"])
        k1 = [c["parameters"]["k1"] * 1e5 for c in cs]
        nu = [c["values"]["nu0"] for c in cs]
        p0 = [c["values"]["p0_Pa"] for c in cs]
        th = [(float(k), n, p) for mm, k, n, p in zip(t5["method"], t5["k1_N_per_m"], t5["nu0"], t5["p0_Pa"]) if mm == m]
        (line,) = ax[0].plot(k1, nu, "o-", label=f"{m} (fe2dem)")
        ax[0].plot([t[0] for t in th], [t[1] for t in th], "s--", color=line.get_color(), mfc="none", label=f"{m} (thesis)")
        ax[1].plot(k1, [max(p, 1e-7) for p in p0], "o-", color=line.get_color())
        ax[1].plot([t[0] for t in th], [t[2] for t in th], "s--", color=line.get_color(), mfc="none")
        for c, t in zip(cs, th):
            rows.append({"method": m, "k1_N_per_m": c["parameters"]["k1"] * 1e5, "nu0": c["values"]["nu0"],
                         "nu0_thesis": t[1], "p0_Pa": c["values"]["p0_Pa"], "p0_thesis_Pa": t[2],
                         "solid": c["values"]["solid"], "energy_ratio": c["values"]["energy_ratio"],
                         "coordination_nonrattler": c["values"]["coordination_nonrattler"]})
    ax[0].set_xlabel("k1 [N/m]")
    ax[0].set_ylabel("nu0 after preparation")
    ax[0].legend(fontsize=7)
    ax[1].set_yscale("log")
    ax[1].set_xlabel("k1 [N/m]")
    ax[1].set_ylabel("p0 [Pa] (circles fe2dem, squares thesis)")
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle("Table 5: preparation methods, mu = 0.2, k2 = 100e5 N/m, 1331 particles")
    save(fig, figdir, "table5_preparation.png")
    res["table5"] = rows


def prep_friction(work, figdir, res):
    s = sweep(work, "prep_friction")
    if not s:
        return
    fig, ax = plt.subplots(figsize=(5.5, 4))
    out = []
    for k1 in (10, 20):
        cs = sorted((c for c in s["cases"] if c["parameters"]["k1"] == k1), key=lambda c: c["parameters"]["mu"])
        ax.plot([c["parameters"]["mu"] for c in cs], [c["values"]["nu0"] for c in cs], "o-", label=f"k1 = {k1}e5 N/m")
        out += [{"k1_N_per_m": k1 * 1e5, "mu": c["parameters"]["mu"], "nu0": c["values"]["nu0"], "p0_Pa": c["values"]["p0_Pa"]} for c in cs]
    ax.set_xlabel("preparation friction mu")
    ax.set_ylabel("nu0 at p_ref = 6e3 Pa (swelling 2)")
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title("Fig. 15: lower friction, denser sample")
    save(fig, figdir, "prep_friction.png")
    res["prep_friction"] = out


def loading_stress_at(d, eps):
    """Bottom-wall stress on the loading branch at volumetric strain eps (interpolated)."""
    x, y, u = d["volumetric_strain"], d["stress_bottom_Pa"], d["unloading"]
    for i in range(1, len(x)):
        if u[i] == 0 and x[i - 1] <= eps <= x[i]:
            w = (eps - x[i - 1]) / (x[i] - x[i - 1]) if x[i] > x[i - 1] else 1.0
            return y[i - 1] + w * (y[i] - y[i - 1])
    return math.nan


def regions(d):
    """Secant moduli of the soft (eps_vol < 0.1) and stiff (0.1 .. max) regions of a
    compaction curve (thesis section 4.3.4), and their ratio."""
    s0 = d["stress_bottom_Pa"][0]
    s1 = loading_stress_at(d, 0.1)
    i = max(range(len(d["volumetric_strain"])), key=lambda k: d["volumetric_strain"][k])
    emax, smax = d["volumetric_strain"][i], d["stress_bottom_Pa"][i]
    soft, stiff = (s1 - s0) / 0.1, (smax - s1) / (emax - 0.1)
    return {"soft_secant_Pa": soft, "stiff_secant_Pa": stiff, "stiff_over_soft": stiff / soft if soft > 0 else math.nan}


def compaction_grid(work, figdir, res):
    s = sweep(work, "compaction_k1_mu")
    if not s:
        return
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True)
    out = []
    shape = []
    for ax, k1 in zip(axes.flat, (10, 20, 30, 40)):
        curves_k1 = {}
        for c in sorted((c for c in s["cases"] if c["parameters"]["k1"] == k1), key=lambda c: c["parameters"]["mu"]):
            d = columns(case_file(work, "compaction_k1_mu", c, "compaction.csv"))
            curves_k1[c["parameters"]["mu"]] = d
            ax.plot(d["volumetric_strain"], [v / 1e6 for v in d["stress_bottom_Pa"]], lw=1.2, label=f"mu = {c['parameters']['mu']}")
            out.append({"k1_N_per_m": k1 * 1e5, "mu": c["parameters"]["mu"], **c["values"], **regions(d)})
        if 0.1 in curves_k1 and 0.4 in curves_k1:
            # "Friction scales the curve without changing its shape" (section 5.3.5): the
            # ratio of the mu = 0.4 and mu = 0.1 loading curves along the strain.
            eps = (0.05, 0.1, 0.15, 0.19)
            shape.append({"k1_N_per_m": k1 * 1e5, "eps": eps,
                          "ratio_mu04_mu01": [loading_stress_at(curves_k1[0.4], e) / loading_stress_at(curves_k1[0.1], e) for e in eps]})
        ax.set_title(f"k1 = {k1}e5 N/m")
        ax.grid(alpha=0.3)
        ax.set_ylabel("bottom-wall stress [MPa]")
        ax.legend(fontsize=8)
    for ax in axes[1]:
        ax.set_xlabel("eps_vol")
    fig.suptitle("Figs. 22/26: compaction after swelling 2 (prep mu = 0.2), T = 10 t_u")
    save(fig, figdir, "compaction_k1_mu.png")
    res["compaction_k1_mu"] = out
    res["friction_shape"] = shape


def curves(work, figdir, res, name, key, title, file, legend):
    s = sweep(work, name)
    if not s:
        return
    fig, ax = plt.subplots(figsize=(6, 4.2))
    out = []
    for c in sorted(s["cases"], key=lambda c: c["parameters"][key]):
        d = columns(case_file(work, name, c, "compaction.csv"))
        ax.plot(d["volumetric_strain"], [v / 1e6 for v in d["stress_bottom_Pa"]], lw=1.2, label=legend(c["parameters"][key]))
        out.append({key: c["parameters"][key], **c["values"], **regions(d)})
    ax.set_xlabel("eps_vol")
    ax.set_ylabel("bottom-wall stress [MPa]")
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title(title)
    save(fig, figdir, file)
    res[name] = out


def k2_same_sample(work, figdir, res):
    out = []
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for k2 in (100, 200):
        p = os.path.join(work, "k2_same_sample", f"k2_{k2}", "summary.json")
        if not os.path.exists(p):
            return
        with open(p) as f:
            c = json.load(f)["stages"][0]["compaction"]
        d = columns(os.path.join(work, "k2_same_sample", f"k2_{k2}", "compaction.csv"))
        ax.plot(d["volumetric_strain"], [v / 1e6 for v in d["stress_bottom_Pa"]], lw=1.2, label=f"k2* = {k2}e5 N/m")
        out.append({"k2_max": k2, "stress_bottom_max_Pa": c["stress_bottom_max_Pa"], "elastic_recovery": c["elastic_recovery"]})
    ax.set_xlabel("eps_vol")
    ax.set_ylabel("bottom-wall stress [MPa]")
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title("Fig. 27 on one prepared sample (k1 = 20e5, mu = 0.1)")
    save(fig, figdir, "k2_same_sample.png")
    res["k2_same_sample"] = out


def multistep(work, figdir, res):
    p = os.path.join(work, "multistep", "summary.json")
    if not os.path.exists(p):
        return
    with open(p) as f:
        s = json.load(f)
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    out = []
    for i in range(1, 11):
        d = columns(os.path.join(work, "multistep", f"compaction_step{i}.csv"))
        ax.plot(d["volumetric_strain"], [v / 1e6 for v in d["stress_bottom_Pa"]], lw=1, label=f"step {i}" if i in (1, 5, 10) else None)
        st = next(x for x in s["stages"] if x["name"] == f"step{i}")
        out.append({"step": i, "stress_bottom_max_Pa": st["compaction"]["stress_bottom_max_Pa"],
                    "volumetric_strain_max": st["compaction"]["volumetric_strain_max"],
                    "elastic_energy_at_max_J": st["compaction"]["elastic_energy_at_max_J"]})
    ref = sweep(work, "strain_rate")
    if ref:
        c = next((c for c in ref["cases"] if c["parameters"]["T"] == 100), None)
        if c:
            d = columns(case_file(work, "strain_rate", c, "compaction.csv"))
            ax.plot(d["volumetric_strain"], [v / 1e6 for v in d["stress_bottom_Pa"]], "r--", lw=1.5, label="one step, T = 100 t_u")
            res["multistep_reference_stress_bottom_max_Pa"] = c["values"]["stress_bottom_max_Pa"]
    ax.set_xlabel("eps_vol (relative to the box before each step)")
    ax.set_ylabel("bottom-wall stress [MPa]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Section 5.5: 10 increments of 0.002 m, T = 10 t_u, k1 = 30e5, mu = 0.1")
    save(fig, figdir, "multistep.png")
    res["multistep"] = out


def hydrostatic(work, figdir, res):
    d = os.path.join(work, "hydrostatic")
    if not os.path.exists(os.path.join(d, "summary.json")):
        return
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    h = columns(os.path.join(d, "hydrostatic.csv"))
    t = columns(os.path.join(d, "hardening.csv"))
    t7 = columns(os.path.join(DATA, "table7_camclay_hardening.csv"))
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.plot(h["volumetric_strain"], h["pressure_Pa"], lw=1, label="p vs eps_vol (fe2dem)")
    ax.plot(t["eps_vol_pl"], t["p_c_Pa"], "g*", ms=9, label="hardening table (fe2dem, eps_vol_pl)")
    ax.plot(t7["eps_vol_pl"], t7["p_c_Pa"], "ks", mfc="none", label="Table 7 (thesis)")
    ax.set_yscale("log")
    ax.set_xlabel("volumetric strain")
    ax.set_ylabel("p [Pa]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Section 6.2: hydrostatic compression, k1 = 30e5, mu = 0.1")
    save(fig, figdir, "hydrostatic.png")
    st = next(x for x in s["stages"] if "hydrostatic" in x)["hydrostatic"]
    res["hydrostatic"] = {k: v for k, v in st.items() if k != "hardening_table"}
    res["hardening_table"] = st["hardening_table"]
    res["table7"] = [{"eps_vol_pl": e, "p_c_Pa": p} for e, p in zip(t7["eps_vol_pl"], t7["p_c_Pa"])]


def triaxial(work, figdir, res):
    s = sweep(work, "triaxial_pressures")
    if not s:
        return
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    out = []
    styles = {"with_adhesion": "-", "repulsive": "--"}
    for c in sorted(s["cases"], key=lambda c: (c["parameters"].get("coulomb", ""), c["parameters"]["p_ref"])):
        d = columns(case_file(work, "triaxial_pressures", c, "triaxial.csv"))
        coulomb = c["parameters"].get("coulomb", "with_adhesion")
        lab = f"p_ref = {c['parameters']['p_ref'] * 1e5:.0e} Pa, {coulomb}"
        ax[0].plot(d["axial_strain"], d["q_over_p"], styles[coulomb], lw=1.2, label=lab)
        out.append({"p_ref_Pa": c["parameters"]["p_ref"] * 1e5, "coulomb_limit": coulomb, **c["values"]})
    for coulomb, mk in (("with_adhesion", "o-"), ("repulsive", "s--")):
        pts = sorted((r["p_ref_Pa"], r["M_critical_state"], r["M_love_weber"]) for r in out if r["coulomb_limit"] == coulomb)
        if pts:
            ax[1].plot([p[0] for p in pts], [p[1] for p in pts], mk, label=f"{coulomb}: walls")
            ax[1].plot([p[0] for p in pts], [p[2] for p in pts], mk, mfc="none", label=f"{coulomb}: Love-Weber")
    for a in ax:
        a.axhline(0.6, color="k", ls=":", lw=1, label="thesis M = 0.6")
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    ax[0].set_xlabel("axial strain")
    ax[0].set_ylabel("q/p")
    ax[1].set_xscale("log")
    ax[1].set_xlabel("p_ref [Pa]")
    ax[1].set_ylabel("M = q/p at the critical state")
    fig.suptitle("Section 6.3: triaxial, sides servo-held at p_ref, k1 = 30e5, mu = 0.1")
    save(fig, figdir, "triaxial.png")
    res["triaxial"] = out


def timing(work, res):
    p = os.path.join(work, "timing", "summary.json")
    if not os.path.exists(p):
        return
    with open(p) as f:
        s = json.load(f)
    res["timing"] = {"steps": s["steps"], "elapsed_s": s["elapsed_s"], "particle_steps_per_s": s["particle_steps_per_s"],
                     "n_particles": s["n_particles"], "compaction": s["stages"][0]["compaction"],
                     "projected_T_1e4_tu_s": s["elapsed_s"] * 1000}


def main(work, figdir):
    os.makedirs(figdir, exist_ok=True)
    res = {}
    timing(work, res)
    table5(work, figdir, res)
    prep_friction(work, figdir, res)
    compaction_grid(work, figdir, res)
    curves(work, figdir, res, "k2", "k2_max", "Fig. 27: k2* (k1 = 20e5, mu = 0.1)", "k2.png", lambda v: f"k2* = {v}e5 N/m")
    curves(work, figdir, res, "strain_rate", "T", "Fig. 31: period of the compaction (k1 = 30e5, mu = 0.1)",
           "strain_rate.png", lambda v: f"T = {v} t_u")
    k2_same_sample(work, figdir, res)
    multistep(work, figdir, res)
    hydrostatic(work, figdir, res)
    triaxial(work, figdir, res)
    with open(os.path.join(work, "results.json"), "w") as f:
        json.dump(res, f, indent=1)
    print(os.path.join(work, "results.json"))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
