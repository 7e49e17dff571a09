#!/usr/bin/python3
"""Figure of a `fe2dem calibrate` run, DIR/calibration.png: the hardening table (the seeds'
mean with a +-1 sd band and each seed, log scale; further hydrostatic tests' means dashed), the critical state (the particles' p, q
at each confinement and seed, with the fitted line q = M p + c), and the hydrostatic tests'
unloading branches with the fitted porous elasticity, and with yield probes the yield points,
the plastic flow past them and each seed's fitted surface on the triaxial meridians.
Usage: plot_calibration.py DIR"""
import json
import math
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
    ys = s.get("yield_surface")
    fig, ax = plt.subplots(1, 4 if ys else 3, figsize=(20 if ys else 15, 4.6))
    h = s["hardening"]
    e, m, sd = h["eps_vol_pl"], h["p_c_Pa_mean"], h["p_c_Pa_sd"]
    ax[0].fill_between(e, [max(a - b, 1) for a, b in zip(m, sd)], [a + b for a, b in zip(m, sd)],
                       alpha=0.3, label="mean +- 1 sd")
    for k in range(len(h["p_c_Pa_per_seed"][0])):
        ax[0].plot(e, [row[k] for row in h["p_c_Pa_per_seed"]], lw=0.8, label=f"seed run {k + 1}")
    ax[0].plot(e, m, "k", lw=2, label="mean (the material's)")
    for f in s.get("further_hydrostatic", []):  # each further test's own material
        fh = f["hardening"]
        ax[0].plot(fh["eps_vol_pl"], fh["p_c_Pa_mean"], "k--", lw=1.5, label=f"mean, test '{f['name']}'")
    ax[0].set_yscale("log")
    ax[0].set_xlabel("plastic volumetric log strain")
    ax[0].set_ylabel("p_c, Kirchhoff (Pa)")
    ax[0].set_title("hardening (porous elastic part removed)")
    ax[0].legend(fontsize="small")
    cs = s["critical_state"]
    pmax = 0
    for c in cs["per_confinement"]:
        p, q = c["p_love_weber_Pa"]["values"], c["q_love_weber_Pa"]["values"]
        ax[1].plot([v / 1e3 for v in p], [v / 1e3 for v in q], "o",
                   label=f"confinement {c['confinement_Pa']:.3g} Pa")
        pmax = max(pmax, max(p))
    M, c0 = cs["M"]["mean"], cs["cohesion_Pa"]["mean"]
    xs = [0, 1.1 * pmax]
    ax[1].plot([x / 1e3 for x in xs], [(M * x + c0) / 1e3 for x in xs], "k-",
               label=f"q = M p + c: M = {M:.3g} +- {cs['M']['sd']:.2g}, c = {c0:.3g} Pa")
    ax[1].set_xlabel("p, Love-Weber (kPa)")
    ax[1].set_ylabel("q, Love-Weber (kPa)")
    ax[1].set_title("critical state (last quarter of each triaxial)")
    ax[1].legend(fontsize="small")
    pe = s["porous_elasticity"]
    for k, run in enumerate(r for r in s["runs"] if r["name"].startswith("hydrostatic_seed")):
        rows = read(os.path.join(d, "cases", run["name"], "hydrostatic.csv"))
        if not rows:
            continue
        # The fitted branch: from the peak strain down to 2 % of its pressure.
        ev, pc = rows["volumetric_strain"], rows["pressure_Pa"]
        top = max(range(len(ev)), key=lambda i: ev[i])
        un = []
        for i in range(top, len(ev)):
            if pc[i] < 0.02 * pc[top]:
                break
            un.append(i)
        lnv = [math.log(1 - ev[i]) for i in un]
        pk = [(1 - ev[i]) * pc[i] for i in un]
        ax[2].plot([v / 1e6 for v in pk], lnv, ".", ms=3, label=f"{run['name']}")
        kh, pt = pe["kappa_hat"]["values"][k], pe["tensile_limit_Pa"]["values"][k]
        ax[2].plot([p / 1e6 for p in pk], [lnv[0] - kh * math.log((p + pt) / (pk[0] + pt)) for p in pk],
                   "k-", lw=0.8)
    ax[2].set_xlabel("p, Kirchhoff (MPa)")
    ax[2].set_ylabel("ln V/V0")
    ax[2].set_title(f"hydrostatic unloading; porous fit kappa = {pe['kappa']['mean']:.3g} +- {pe['kappa']['sd']:.2g}", fontsize=10)
    ax[2].legend(fontsize="small")
    if ys:
        yield_panel(ax[3], ys)
    fig.tight_layout()
    out = os.path.join(d, "calibration.png")
    fig.savefig(out, dpi=120)
    print(out)


def yield_panel(ax, ys):
    """The probes' yield points (one marker per seed), the plastic flow past them (arrows) and
    each seed's fitted surface:
    sqrt((p + X - a)^2 / b^2 + t^2 / M^2) = a, t = q (compression), |q| / K (extension)."""
    for i, pr in enumerate(ys["probes"]):
        pts = [y for y in pr["seeds"] if y["found"]]
        ax.plot([y["p_Pa"] / 1e6 for y in pts], [y["q_Pa"] / 1e6 for y in pts], "o", color=f"C{i}",
                label=f"towards ({pr['target_p_Pa'] / 1e6:.3g}, {pr['target_q_Pa'] / 1e6:.3g}) MPa: "
                      f"{pr['found']} of {len(pr['seeds'])}")
        ax.plot([pr["target_p_Pa"] / 1e6], [pr["target_q_Pa"] / 1e6], "x", color=f"C{i}")
        # The plastic flow past each yield point: its direction in (eps_v, eps_q) drawn in
        # (p, q) (work-conjugate axes), at the stress where it was read.
        span = 0.08 * max(pr["target_p_Pa"] for pr in ys["probes"]) / 1e6
        for y in (y for y in pts if "flow_angle_deg" in y):
            th = math.radians(y["flow_angle_deg"])
            ax.annotate("", xy=(y["flow_p_Pa"] / 1e6 + span * math.cos(th), y["flow_q_Pa"] / 1e6 + span * math.sin(th)),
                        xytext=(y["flow_p_Pa"] / 1e6, y["flow_q_Pa"] / 1e6),
                        arrowprops=dict(arrowstyle="->", color=f"C{i}", lw=0.8))
    for f in (f for f in ys["fits"] if f["fitted"]):
        a, b, K, M, X = f["a_Pa"], f["beta"], f["K"], f["M"], f["X_Pa"]
        for sign, g in ((1, 1), (-1, K)):
            ps, qs = [], []
            for k in range(201):
                th = math.pi * k / 200  # from the isotropic yield point round to the tensile one
                p = a + a * math.cos(th) * (b if math.cos(th) > 0 else 1) - X
                ps.append(p / 1e6)
                qs.append(sign * g * M * a * math.sin(th) / 1e6)
            ax.plot(ps, qs, "k-", lw=0.6)
    # The probes' region (a fit far off it would hide the points).
    pmax = max(pr["target_p_Pa"] for pr in ys["probes"]) / 1e6
    qmax = max(abs(pr["target_q_Pa"]) for pr in ys["probes"]) / 1e6
    ax.set_xlim(-0.05 * pmax, 1.15 * pmax)
    ax.set_ylim(-1.6 * qmax, 1.6 * qmax)
    ax.axhline(0, color="0.7", lw=0.5)
    ax.set_xlabel("p (MPa)")
    ax.set_ylabel("q = sigma_lateral - sigma_axial (MPa)")
    title = "yield points, plastic flow, fitted surfaces\n" + ", ".join(
        f"{k} = {ys[k]['mean']:.3g} +- {ys[k]['sd']:.2g}" for k in ("beta", "K", "flow_M") if k in ys)
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize="x-small")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
