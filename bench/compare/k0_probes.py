#!/usr/bin/python3
"""Collects and draws bench/compare/k0_probes: per probe and seed the state the uniaxial
strain left (its preconsolidation), the probe's start, its yield point and the plastic flow
past it (each run's yield_points.csv, lab/yield_surface.h) -> WORK/k0_yield_points.csv; per
probe the seeds' mean beside the crossing of the probe's ray with the isotropic Cam Clay
surfaces through the mean preconsolidation point (the probed material's beta, K and M from
data/calibrated/thesis_material_probed_camclay.yaml, and beta = K = 1), as Cam Clay's
isotropic hardening would have them after the same loading, and the flow the potential
(flow_M) and the associated normal give there; WORK/k0_probes.png with the
isotropically consolidated probes of CAL_DIR/yield_points.csv when given.
Usage: k0_probes.py WORK [CAL_DIR]"""
import csv
import math
import os
import re
import sys


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def signed_q(r):
    return 0.5 * (float(r["sxx"]) + float(r["syy"])) - float(r["szz"])


def material():
    here = os.path.dirname(os.path.abspath(__file__))
    text = open(os.path.join(here, "../../data/calibrated/thesis_material_probed_camclay.yaml")).read()
    get = lambda k: float(re.search(r"^  %s: ([-0-9.e+]+)" % k, text, re.M).group(1))  # noqa: E731
    return {k: get(k) for k in ("M", "flow_M", "beta", "K", "tensile_strength")}


def size(p, q, a, M, beta, K, X):
    d = p + X - a
    b = beta if d > 0 else 1.0
    t = q if q >= 0 else -q / K
    return math.sqrt(d * d / (b * b) + t * t / (M * M))


def size_through(p, q, M, beta, K, X):
    lo, hi = math.log(1e-9 * (p + X + abs(q))), math.log(10 * (p + X + abs(q)))
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        (lo, hi) = (mid, hi) if size(p, q, math.exp(mid), M, beta, K, X) > math.exp(mid) else (lo, mid)
    return math.exp(lo)


def crossing(p0, q0, p1, q1, a, M, beta, K, X):
    """Where the ray from (p0, q0) towards (p1, q1) leaves the surface of size a (or None)."""
    if size(p0, q0, a, M, beta, K, X) >= a:
        return None
    lo, hi = 0.0, 1.0
    while size(p0 + hi * (p1 - p0), q0 + hi * (q1 - q0), a, M, beta, K, X) < a:
        hi *= 2
        if hi > 64:
            return None
    for _ in range(100):
        u = 0.5 * (lo + hi)
        (lo, hi) = (u, hi) if size(p0 + u * (p1 - p0), q0 + u * (q1 - q0), a, M, beta, K, X) < a else (lo, u)
    return p0 + lo * (p1 - p0), q0 + lo * (q1 - q0)


def normal_angle(p, q, a, Mg, beta, K, X):
    d = p + X - a
    b = beta if d > 0 else 1.0
    qq = q if q >= 0 else q / (K * K)
    return math.degrees(math.atan2(qq / (Mg * Mg), d / (b * b)))


def main(work, cal):
    m = material()
    runs = []
    for name in sorted(os.listdir(work)):
        mt = re.fullmatch(r"probe_(\d+)_seed(\d+)", name)
        if not mt or not os.path.exists(os.path.join(work, name, "yield_points.csv")):
            continue
        pr = rows(os.path.join(work, name, "probe.csv"))
        seg = lambda k: [r for r in pr if r["segment"] == str(k)]  # noqa: E731
        y = rows(os.path.join(work, name, "yield_points.csv"))[-1]  # the probe: the last stress segment
        runs.append({"probe": int(mt.group(1)), "seed": int(mt.group(2)),
                     "pre_p_Pa": float(seg(1)[-1]["p"]), "pre_q_Pa": signed_q(seg(1)[-1]),
                     "start_p_Pa": float(seg(2)[-1]["p"]), "start_q_Pa": signed_q(seg(2)[-1]),
                     **{k: float(v) for k, v in y.items() if k != "segment"}})
    if not runs:
        sys.exit(f"k0_probes.py: no finished probes in {work}")
    cols = list(runs[0].keys())
    with open(os.path.join(work, "k0_yield_points.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in runs:
            w.writerow([r[c] for c in cols])
    mean = lambda xs: sum(xs) / len(xs)  # noqa: E731
    pc, qc = mean([r["pre_p_Pa"] for r in runs]), mean([r["pre_q_Pa"] for r in runs])
    X = m["tensile_strength"]
    surfaces = {"probed (beta %.2f, K %.2f)" % (m["beta"], m["K"]): (m["beta"], m["K"], m["flow_M"]),
                "beta = K = 1": (1.0, 1.0, m["M"])}
    print(f"preconsolidation (uniaxial strain 5 %): p = {pc / 1e6:.3f} MPa, q = {qc / 1e6:.3f} MPa "
          f"(q/p = {qc / pc:.3f}); {len(runs)} probes")
    print("probe target (MPa) | found | yield (p, q) MPa, seeds' mean | flow angle (deg) | "
          + " | ".join(f"Cam Clay {n}: crossing, flow_M / associated angle" for n in surfaces))
    for k in sorted({r["probe"] for r in runs}):
        rs = [r for r in runs if r["probe"] == k]
        found = [r for r in rs if r["found"] == 1]
        p0, q0 = mean([r["start_p_Pa"] for r in rs]), mean([r["start_q_Pa"] for r in rs])
        p1, q1 = rs[0]["target_p_Pa"], rs[0]["target_q_Pa"]
        line = f"({p1 / 1e6:.2f}, {q1 / 1e6:.2f}) | {len(found)}/{len(rs)} | "
        if found:
            yp, yq = mean([r["p_Pa"] for r in found]), mean([r["q_Pa"] for r in found])
            ang = [r["flow_angle_deg"] for r in found]
            line += f"({yp / 1e6:.2f}, {yq / 1e6:.2f}) | " + "/".join(f"{a:.0f}" for a in ang)
        else:
            line += "- | -"
        for n, (beta, K, Mg) in surfaces.items():
            a = size_through(pc, qc, m["M"], beta, K, X)
            c = crossing(p0, q0, p1, q1, a, m["M"], beta, K, X)
            if c is None:
                line += " | outside"
            else:
                line += (f" | ({c[0] / 1e6:.2f}, {c[1] / 1e6:.2f}), "
                         f"{normal_angle(c[0], c[1], a, Mg, beta, K, X):.0f}/{normal_angle(c[0], c[1], a, m['M'], beta, K, X):.0f}")
        print(line)
    draw(work, cal, runs, m, pc, qc, surfaces)


def draw(work, cal, runs, m, pc, qc, surfaces):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 6))
    X = m["tensile_strength"]
    span = 0.25

    def arrow(p, q, deg, color):
        th = math.radians(deg)
        ax.annotate("", xy=(p / 1e6 + span * math.cos(th), q / 1e6 + span * math.sin(th)), xytext=(p / 1e6, q / 1e6),
                    arrowprops=dict(arrowstyle="->", color=color, lw=0.9))

    for k in sorted({r["probe"] for r in runs}):
        rs = [r for r in runs if r["probe"] == k]
        c = f"C{k - 1}"
        found = [r for r in rs if r["found"] == 1]
        ax.plot([r["p_Pa"] / 1e6 for r in found], [r["q_Pa"] / 1e6 for r in found], "o", color=c,
                label=f"from the mold's state, towards ({rs[0]['target_p_Pa'] / 1e6:.2g}, "
                      f"{rs[0]['target_q_Pa'] / 1e6:.2g}) MPa: {len(found)} of {len(rs)}")
        ax.plot([rs[0]["target_p_Pa"] / 1e6], [rs[0]["target_q_Pa"] / 1e6], "x", color=c)
        for r in found:
            arrow(r["flow_p_Pa"], r["flow_q_Pa"], r["flow_angle_deg"], c)
    ax.plot([r["pre_p_Pa"] / 1e6 for r in runs], [r["pre_q_Pa"] / 1e6 for r in runs], "ks", ms=4,
            label="after the uniaxial strain (the preconsolidation)")
    ax.plot([r["start_p_Pa"] / 1e6 for r in runs], [r["start_q_Pa"] / 1e6 for r in runs], "k^", ms=4,
            label="the probes' start")
    if cal:
        iso = [r for r in rows(os.path.join(cal, "yield_points.csv")) if r["found"] == "1"]
        ax.plot([float(r["p_Pa"]) / 1e6 for r in iso], [float(r["q_Pa"]) / 1e6 for r in iso], "o", mfc="none",
                color="0.5", label="isotropically consolidated to 2.4 MPa (calibration)")
        for r in iso:
            arrow(float(r["flow_p_Pa"]), float(r["flow_q_Pa"]), float(r["flow_angle_deg"]), "0.5")
    for (n, (beta, K, _)), style in zip(surfaces.items(), ("k-", "k--")):
        a = size_through(pc, qc, m["M"], beta, K, X)
        for sign, g in ((1, 1), (-1, K)):
            ps, qs = [], []
            for i in range(201):
                th = math.pi * i / 200
                ps.append((a + a * math.cos(th) * (beta if math.cos(th) > 0 else 1) - X) / 1e6)
                qs.append(sign * g * m["M"] * a * math.sin(th) / 1e6)
            ax.plot(ps, qs, style, lw=0.7, label=f"Cam Clay {n} through the preconsolidation" if sign > 0 else None)
    pmax = 1.1 * max(pc, max(r["target_p_Pa"] for r in runs)) / 1e6
    for beta, K, _ in surfaces.values():  # the surfaces' isotropic tips too
        pmax = max(pmax, 1.05 * (size_through(pc, qc, m["M"], beta, K, X) * (1 + beta) - X) / 1e6)
    ax.plot([0, pmax], [0, m["M"] * pmax], ":", color="0.4", lw=0.8, label=f"q = M p, M = {m['M']:.3g}")
    ax.set_xlim(0, pmax)
    ax.axhline(0, color="0.8", lw=0.5)
    ax.set_xlabel("p (MPa)")
    ax.set_ylabel("q = sigma_axial - sigma_lateral, compression (MPa)")
    ax.set_title("yield points and plastic flow (arrows, in (eps_v, eps_q)) of the RVE", fontsize=10)
    ax.legend(fontsize="x-small", loc="upper left")
    fig.tight_layout()
    out = os.path.join(work, "k0_probes.png")
    fig.savefig(out, dpi=150)
    print(out)


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2] if len(sys.argv) == 3 else None)
