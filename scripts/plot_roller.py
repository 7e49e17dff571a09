#!/usr/bin/python3
"""Figures of a `fe2dem macro` run with a drum rolling passes (docs/roller.md),
DIR/roller.png: the rolled zone's volume fraction (or volumetric strain) against the pass,
the profile over depth after each pass, the surface after each pass (rut behind, bow wave
ahead), the contact pressure under the drum at each pass's middle step, the stresses left
over depth after each pass, and the drum's work per pass split into the energy the layer
stored and the energy it dissipated; and
DIR/drum.png: the drum's sinkage, contact length and horizontal force along the path.
Usage: plot_roller.py DIR"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_dem import read  # noqa: E402


def by_pass(table):
    """{pass: {column: [values]}} of a per-pass table."""
    out = {}
    for i, k in enumerate(table["pass"]):
        rows = out.setdefault(int(k), {c: [] for c in table})
        for c in table:
            rows[c].append(table[c][i])
    return out


def main(d):
    passes = read(os.path.join(d, "passes.csv"))
    if not passes:
        sys.exit(f"{d}/passes.csv has no rows (no pass has ended)")
    surface = by_pass(read(os.path.join(d, "surface_profiles.csv")))
    depth = by_pass(read(os.path.join(d, "depth_profiles.csv")))
    curve = read(os.path.join(d, "curve.csv"))
    contact = read(os.path.join(d, "drum_contact.csv"))
    has_nu = all(v == v for v in passes["volume_fraction"])  # NaN without an initial fraction
    key, label = ("volume_fraction", "volume fraction") if has_nu else ("eps_vol", "volumetric strain 1 - V/V0")

    fig, ax = plt.subplots(2, 3, figsize=(15, 8))
    start = curve[key][0] if key in curve else 0.0  # before the first pass
    ax[0, 0].plot([0] + passes["pass"], [start] + passes[key], "o-")
    ax[0, 0].set_xlabel("pass")
    ax[0, 0].set_ylabel(f"rolled zone {label}")
    for k, rows in depth.items():
        ax[0, 1].plot(rows[key], [1e3 * z for z in rows["depth"]], ".-", label=f"pass {k}")
    ax[0, 1].invert_yaxis()
    ax[0, 1].set_xlabel(label)
    ax[0, 1].set_ylabel("depth (mm)")
    ax[0, 1].set_title("mid-zone profile", fontsize=9)
    ax[0, 1].legend(fontsize=7)
    for k, rows in surface.items():
        x = [X + u for X, u in zip(rows["X"], rows["ux"])]
        ax[1, 0].plot(x, [1e3 * v for v in rows["uv"]], label=f"pass {k}")
    ax[1, 0].axhline(0, color="k", lw=0.5)
    ax[1, 0].set_xlabel("x (m)")
    ax[1, 0].set_ylabel("surface displacement (mm)")
    ax[1, 0].legend(fontsize=7)
    # The contact pressure at the middle step of each pass.
    if contact and curve:
        ends = [0.0] + passes["time"]
        for k in range(1, len(ends)):
            mid = 0.5 * (ends[k - 1] + ends[k])
            steps = [s for s, t in zip(contact["step"], contact["time"]) if ends[k - 1] < t <= ends[k]]
            if not steps:
                continue
            times = {s: t for s, t in zip(contact["step"], contact["time"])}
            s_mid = min(set(steps), key=lambda s: abs(times[s] - mid))
            idx = [i for i, s in enumerate(contact["step"]) if s == s_mid]
            ax[1, 1].plot([contact["x"][i] for i in idx], [contact["pressure_Pa"][i] / 1e3 for i in idx], ".-",
                          label=f"pass {k}, t = {times[s_mid]:.3g}")
        ax[1, 1].set_xlabel("x (m)")
        ax[1, 1].set_ylabel("contact pressure (kPa)")
        ax[1, 1].legend(fontsize=7)
    # What each pass leaves: the horizontal stress over depth, and where the work went.
    if any("sigma_x_Pa" in r for r in depth.values()):
        for k, rows in depth.items():
            ax[0, 2].plot([v / 1e3 for v in rows["sigma_x_Pa"]], [1e3 * z for z in rows["depth"]], ".-",
                          label=f"pass {k}")
        ax[0, 2].invert_yaxis()
        ax[0, 2].set_xlabel("residual stress along the path (kPa)")
        ax[0, 2].set_ylabel("depth (mm)")
        ax[0, 2].set_title("mid-zone, after each pass", fontsize=9)
        ax[0, 2].legend(fontsize=7)
    if "dissipated_J_per_m" in passes:
        w = 0.4
        ax[1, 2].bar([k - w / 2 for k in passes["pass"]], passes["drum_work_J_per_m"], w, label="drum work")
        ax[1, 2].bar([k + w / 2 for k in passes["pass"]], passes["dissipated_J_per_m"], w, label="dissipated")
        ax[1, 2].plot(passes["pass"], passes["stored_energy_J_per_m"], "ko-", ms=3, label="stored (at the pass end)")
        if min(passes["stored_energy_J_per_m"] + passes["dissipated_J_per_m"]) > 0:
            ax[1, 2].set_yscale("log")  # a stiff layer stores a thousandth of the work
        ax[1, 2].set_xlabel("pass")
        ax[1, 2].set_ylabel("energy (J/m)")
        ax[1, 2].legend(fontsize=7)
    for a in ax.flat:
        a.grid(alpha=0.3)
    fig.suptitle(os.path.basename(os.path.normpath(d)))
    fig.tight_layout()
    out = os.path.join(d, "roller.png")
    fig.savefig(out, dpi=110)
    print(out)

    fig, ax = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    ax[0].plot(curve["time"], [1e3 * v for v in curve["drum_sinkage"]])
    ax[0].set_ylabel("sinkage (mm)")
    ax[1].plot(curve["time"], curve["drum_contact_length"])
    ax[1].set_ylabel("contact length (m)")
    ax[2].plot(curve["time"], curve["drum_fx"])
    ax[2].set_ylabel("horizontal force on the drum (N/m)")
    ax[2].set_xlabel("time")
    for t in passes["time"]:
        for a in ax:
            a.axvline(t, color="k", lw=0.4, ls=":")
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    out = os.path.join(d, "drum.png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main(sys.argv[1])
