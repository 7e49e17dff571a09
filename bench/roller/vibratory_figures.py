#!/usr/bin/python3
"""Figure and table of bench/roller/vibratory: FIG_DIR/roller_vibratory.png (the rolled
zone's volume fraction against the pass for every case; the vibratory and the static drum's
contact force, and the vibratory drum's load, over 0.1 s of the first pass; their sinkage
along the first pass) and WORK/vibratory.md (one row per case).
Usage: vibratory_figures.py WORK FIG_DIR"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from plot_dem import read  # noqa: E402
from figures import wall, write_table  # noqa: E402  (bench/roller/figures.py, beside this one)

# name: (label, the exciter's frequency in Hz or None)
CASES = {
    "static": ("static drum, same weight", None),
    "vibratory": ("vibratory, 43 kN/m at 48 Hz (deck)", 48),
    "half_force": ("vibratory, 21.5 kN/m at 48 Hz", 48),
    "f30": ("vibratory, 43 kN/m at 30 Hz", 30),
    "static_subloading": ("static, subloading u = 1800", None),
    "vibratory_subloading": ("vibratory, subloading u = 1800", 48),
    "vibratory_dt_half": ("vibratory, half the time step", 48),
}
START, PASS = 0.05, 0.5  # the first pass runs over [START, START + PASS]


def first_pass(curve):
    """Rows of curve.csv in the first pass's middle (x in 0.35-0.65 m), as index lists."""
    return [i for i, (t, x) in enumerate(zip(curve["time"], curve["drum_x"]))
            if START < t <= START + PASS and 0.35 <= x <= 0.65]


def amplitude(curve, rows, freq):
    """Half the range of the sinkage about its mean over one exciter period (m): the drum's
    vibration, without the trend of its sinkage along the path."""
    if not freq or not rows:
        return 0.0
    t = [curve["time"][i] for i in rows]
    s = [curve["drum_sinkage"][i] for i in rows]
    res = []
    for k, tk in enumerate(t):
        if tk - t[0] < 0.5 / freq or t[-1] - tk < 0.5 / freq:
            continue
        w = [s[j] for j in range(len(t)) if abs(t[j] - tk) <= 0.5 / freq]
        res.append(s[k] - sum(w) / len(w))
    return 0.5 * (max(res) - min(res)) if res else 0.0


def main(work, fig_dir):
    os.makedirs(fig_dir, exist_ok=True)
    runs = {}
    for name in CASES:
        d = os.path.join(work, "cases", name)
        if os.path.exists(os.path.join(d, "summary.json")):
            with open(os.path.join(d, "summary.json")) as f:
                summary = json.load(f)
            runs[name] = (read(os.path.join(d, "passes.csv")), read(os.path.join(d, "curve.csv")), summary,
                          wall(os.path.join(work, "cases", name + ".time")))
    if not runs:
        sys.exit(f"{work}/cases has no finished case")

    fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
    for name, (p, _, _, _) in runs.items():
        style = "s--" if "subloading" in name or "dt_half" in name else "o-"  # beside their twins
        ax[0].plot([0] + p["pass"], [0.5] + p["volume_fraction"], style, ms=4, label=CASES[name][0])
    ax[0].xaxis.set_major_locator(MaxNLocator(integer=True))
    ax[0].set_xlabel("pass")
    ax[0].set_ylabel("rolled zone volume fraction")
    ax[0].legend(fontsize=7)
    for name, style in (("vibratory", "-"), ("static", "--")):
        if name not in runs:
            continue
        c = runs[name][1]
        rows = [i for i in first_pass(c) if c["time"][i] <= START + 0.25]
        rows = [i for i in rows if c["time"][i] >= c["time"][rows[-1]] - 0.1] if rows else []
        t = [c["time"][i] for i in rows]
        ax[1].plot(t, [c["drum_fy"][i] / 1e3 for i in rows], "k" + style, lw=1, label=f"contact force, {name}")
        if name == "vibratory":
            ax[1].plot(t, [c["drum_line_load"][i] / 1e3 for i in rows], "r-", lw=0.8,
                       label="line load + exciter")
        rows = first_pass(c)
        ax[2].plot([c["drum_x"][i] for i in rows], [1e3 * c["drum_sinkage"][i] for i in rows], "k" + style, lw=1,
                   label=name)
    ax[1].set_xlabel("time (s)")
    ax[1].set_ylabel("kN per m of drum width")
    ax[1].legend(fontsize=7)
    ax[2].set_xlabel("drum position, first pass (m)")
    ax[2].set_ylabel("sinkage of the drum's lowest point (mm)")
    ax[2].invert_yaxis()
    ax[2].legend(fontsize=7)
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    out = os.path.join(fig_dir, "roller_vibratory.png")
    fig.savefig(out, dpi=110)
    print(out)

    lines = [
        "| case | ν after pass 1 | ν after pass 2 | ε_vol after pass 2 | rut after pass 2 (mm) | bow wave, pass 1 (mm) "
        "| drum amplitude, pass 1 (mm) | contact force, pass 1 (kN/m) | out of contact | drum work, pass 1 (J/m) "
        "| Newton iterations | wall (s, 1 thread) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name, (p, c, s, w) in runs.items():
        rows = first_pass(c)
        fy = [c["drum_fy"][i] for i in rows]
        air = sum(c["dt"][i] for i in rows if c["drum_nodes_in_contact"][i] == 0)
        span = sum(c["dt"][i] for i in rows)
        nu = p["volume_fraction"]
        last = len(nu) - 1
        lines.append(
            f"| {CASES[name][0]} | {nu[0]:.4f} | {nu[last]:.4f}{'' if last == 1 else f' (pass {last + 1})'} "
            f"| {p['eps_vol'][last]:.4f} | {1e3 * p['rut_depth_m'][last]:.2f} | {1e3 * p['bow_wave_m'][0]:.1f} "
            f"| {1e3 * amplitude(c, rows, CASES[name][1]):.2f} | {min(fy) / 1e3:.1f}–{max(fy) / 1e3:.1f} "
            f"| {100 * air / span:.0f} % | {p['drum_work_J_per_m'][0]:.0f} | {s['steps']['newton_iterations']} "
            f"| {'—' if w != w else f'{w:.0f}'} |")
    write_table(os.path.join(work, "vibratory.md"), lines)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
