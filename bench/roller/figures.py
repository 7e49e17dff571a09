#!/usr/bin/python3
"""Figures and table of bench/roller/run: FIG_DIR/roller_study.png (the default's 8 passes,
scripts/plot_roller.py's figure), FIG_DIR/roller_sweep.png (the rolled zone's volume fraction
against the pass for each factor of the sweep) and WORK/sweep.md (one row per case).
Usage: figures.py WORK FIG_DIR PASSES"""
import os
import shutil
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from plot_dem import read  # noqa: E402

# name: (factor, value, unit); the default is the middle value of every factor.
CASES = {
    "load15": ("line load", 15, "kN/m"),
    "load35": ("line load", 35, "kN/m"),
    "radius050": ("drum radius", 0.5, "m"),
    "radius075": ("drum radius", 0.75, "m"),
    "thick030": ("layer thickness", 30, "mm"),
    "thick080": ("layer thickness", 80, "mm"),
}
DEFAULT = {"line load": 25, "drum radius": 0.6, "layer thickness": 50}


def wall(path):
    try:
        with open(path) as f:
            return float(f.read().split()[-1])
    except (OSError, ValueError, IndexError):
        return float("nan")


def main(work, fig_dir, passes):
    os.makedirs(fig_dir, exist_ok=True)
    default = read(os.path.join(work, "default", "passes.csv"))
    if not default:
        sys.exit(f"{work}/default/passes.csv has no rows")
    shutil.copy(os.path.join(work, "default", "roller.png"), os.path.join(fig_dir, "roller_study.png"))
    runs = []  # (factor, value, unit, passes table cut to `passes`, wall s or NaN)
    for name, (factor, value, unit) in CASES.items():
        p = os.path.join(work, "cases", name, "passes.csv")
        if os.path.exists(p):
            runs.append((factor, value, unit, read(p), wall(os.path.join(work, "cases", name + ".time"))))
    cut = {k: v[:passes] for k, v in default.items()}
    for factor, value in DEFAULT.items():
        unit = next(u for f, _, u in CASES.values() if f == factor)
        runs.append((factor, value, unit, cut, float("nan")))
    runs.sort(key=lambda r: (list(DEFAULT).index(r[0]), r[1]))

    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2), sharey=True)
    nu0 = 0.5
    for i, factor in enumerate(DEFAULT):
        for f, value, unit, t, _ in runs:
            if f != factor:
                continue
            style = "ko-" if value == DEFAULT[factor] else "o-"
            ax[i].plot([0] + t["pass"], [nu0] + t["volume_fraction"], style, ms=4, label=f"{value} {unit}")
        ax[i].set_title(factor, fontsize=10)
        ax[i].xaxis.set_major_locator(MaxNLocator(integer=True))
        ax[i].set_xlabel("pass")
        ax[i].grid(alpha=0.3)
        ax[i].legend(fontsize=8)
    ax[0].set_ylabel("rolled zone volume fraction")
    fig.tight_layout()
    out = os.path.join(fig_dir, "roller_sweep.png")
    fig.savefig(out, dpi=110)
    print(out)

    lines = [
        f"| factor | value | ν after pass 1 | ν after pass {passes} | gain in pass 1 | gain in pass {passes} "
        f"| rut after pass {passes} (mm) | bow wave, pass 1 (mm) | max sinkage, pass 1 (mm) "
        "| contact length, pass 1 (m) | rolling resistance, pass 1 (kN/m) | wall (s, 1 thread) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for factor, value, unit, t, w in runs:
        nu = t["volume_fraction"]
        n = len(nu)
        gain_last = nu[-1] - (nu[-2] if n > 1 else nu0)
        lines.append(
            f"| {factor} | {value} {unit}{' (default)' if value == DEFAULT[factor] else ''} | {nu[0]:.4f} "
            f"| {nu[-1]:.4f}{'' if n == passes else f' (pass {n})'} | {nu[0] - nu0:.4f} | {gain_last:.4f} "
            f"| {1e3 * t['rut_depth_m'][-1]:.2f} | {1e3 * t['bow_wave_m'][0]:.1f} | {1e3 * t['max_sinkage_m'][0]:.2f} "
            f"| {t['contact_length_m'][0]:.3f} | {t['rolling_resistance_N_per_m'][0] / 1e3:.2f} "
            f"| {'—' if w != w else f'{w:.0f}'} |")
    write_table(os.path.join(work, "sweep.md"), lines)


def write_table(path, lines):
    """The Markdown table of `lines` into `path`, and on stdout."""
    table = "\n".join(lines) + "\n"
    with open(path, "w") as f:
        f.write(table)
    print(table)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]))
