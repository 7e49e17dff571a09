#!/usr/bin/python3
"""Figures of a `fe2dem dem` run: DIR/state.png (thesis Fig. 14 layout: energy ratio,
coordination number, pressure, volume fraction vs time); for each stage analysis
compaction*.png (wall stresses, centre of mass, half-box volume fractions vs volumetric
strain, thesis Figs. 22-23), hydrostatic.png (p vs eps_vol with the hardening table, Fig.
36), triaxial.png (q/p, p, q vs axial strain, Fig. 37); without an analysis, compaction.png
from the time series for wall boxes; and contact_scatter.png (normal force vs overlap,
thesis Fig. 28) when the run wrote contact_scatter.csv.  Usage: plot_dem.py DIR"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    try:
        return float(text)
    except ValueError:
        return float("nan")


def read(path):
    """A CSV written by fe2dem as {column: [values]}; empty or non-numeric cells are NaN."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [number(r[k]) for r in rows] for k in rows[0]} if rows else {}


def main(out):
    ts = read(os.path.join(out, "timeseries.csv"))
    if not ts:
        sys.exit(f"{out}/timeseries.csv has no rows")
    t = ts["time_s"]
    fig, ax = plt.subplots(2, 2, figsize=(10, 7))
    ratio = [r if r > 0 else float("nan") for r in ts["energy_ratio"]]
    ax[0, 0].semilogy(t, ratio)
    ax[0, 0].set_ylabel("E_kin / E_elastic")
    ax[0, 1].plot(t, ts["coordination_number"], label="Z = (2M_pp + M_pw)/N")
    ax[0, 1].plot(t, ts["contacts_per_particle"], label="C = M/N (thesis eq. 21)")
    ax[0, 1].set_ylabel("contacts per particle")
    ax[0, 1].legend()
    key = "mean_wall_stress_Pa" if "mean_wall_stress_Pa" in ts else "pressure_Pa"
    ax[1, 0].plot(t, ts[key], label=key.replace("_Pa", " (Pa)"))
    ax[1, 0].plot(t, ts["pressure_Pa"], "--", label="Love-Weber pressure (Pa)")
    ax[1, 0].set_yscale("symlog", linthresh=1e2)
    ax[1, 0].set_ylabel("stress (Pa)")
    ax[1, 0].legend()
    ax[1, 1].plot(t, ts["volume_fraction"])
    ax[1, 1].set_ylabel("volume fraction")
    for a in ax.flat:
        a.set_xlabel("time (s)")
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "state.png"), dpi=110)

    analysed = sorted(f for f in os.listdir(out) if f.startswith("compaction") and f.endswith(".csv"))
    for name in analysed:
        c = read(os.path.join(out, name))
        fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
        ax[0].plot(c["volumetric_strain"], c["stress_bottom_Pa"], label="bottom wall")
        ax[0].plot(c["volumetric_strain"], c["stress_top_Pa"], "--", label="top wall")
        ax[0].set_xlabel("volumetric strain (stage)")
        ax[0].set_ylabel("wall stress (Pa, compression > 0)")
        ax[1].plot(c["volumetric_strain"], c["com_z_m"], label="centre of mass")
        load = [i for i, u in enumerate(c["unloading"]) if u == 0]
        ax[1].plot([c["volumetric_strain"][i] for i in load], [c["com_z_homogeneous_m"][i] for i in load], ":",
                   label="homogeneous compaction (loading)")
        ax[1].set_xlabel("volumetric strain (stage)")
        ax[1].set_ylabel("z (m)")
        ax[2].plot(c["volumetric_strain"], c["volume_fraction_bottom_half"], label="lower half")
        ax[2].plot(c["volumetric_strain"], c["volume_fraction_top_half"], "--", label="upper half")
        ax[2].set_xlabel("volumetric strain (stage)")
        ax[2].set_ylabel("volume fraction")
        for a in ax:
            a.grid(alpha=0.3)
            a.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(out, name.replace(".csv", ".png")), dpi=110)
    if os.path.exists(os.path.join(out, "hydrostatic.csv")):
        h = read(os.path.join(out, "hydrostatic.csv"))
        hard = read(os.path.join(out, "hardening.csv"))
        fig, a = plt.subplots(figsize=(6, 4.5))
        a.semilogy(h["volumetric_strain"], h["pressure_Pa"], label="p vs eps_vol")
        a.semilogy(hard["eps_vol_pl"], hard["p_c_Pa"], "g*", ms=9, label="hardening table (eps_vol_pl)")
        a.set_xlabel("volumetric strain")
        a.set_ylabel("p (Pa)")
        a.grid(alpha=0.3)
        a.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(out, "hydrostatic.png"), dpi=110)
    if os.path.exists(os.path.join(out, "triaxial.csv")):
        tr = read(os.path.join(out, "triaxial.csv"))
        fig, ax = plt.subplots(1, 2, figsize=(10, 4.2))
        ax[0].plot(tr["axial_strain"], tr["q_over_p"])
        ax[0].set_ylabel("q / p")
        ax[1].plot(tr["axial_strain"], tr["p_Pa"], label="p")
        ax[1].plot(tr["axial_strain"], tr["q_Pa"], label="q")
        ax[1].plot(tr["axial_strain"], tr["sigma_3_Pa"], ":", label="sigma_3")
        ax[1].set_ylabel("stress (Pa)")
        ax[1].legend()
        for a in ax:
            a.set_xlabel("axial strain")
            a.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "triaxial.png"), dpi=110)

    if "wall_stress_z_min_Pa" in ts and not analysed:
        fig, a = plt.subplots(figsize=(6, 4.5))
        a.plot(ts["volumetric_strain"], ts["wall_stress_z_min_Pa"], label="bottom wall")
        a.plot(ts["volumetric_strain"], ts["wall_stress_z_max_Pa"], "--", label="top wall")
        a.set_xlabel("volumetric strain  1 - V/V0")
        a.set_ylabel("wall stress (Pa, compression > 0)")
        a.grid(alpha=0.3)
        a.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(out, "compaction.png"), dpi=110)

    scatter = os.path.join(out, "contact_scatter.csv")
    if os.path.exists(scatter):
        sc = read(scatter)
        if sc:
            fig, a = plt.subplots(figsize=(6, 4.5))
            a.scatter(sc["overlap_over_delta_star"], sc["normal_force_N"], s=3)
            a.axvline(1.0, color="k", lw=0.8, ls=":")
            a.set_xlabel("overlap / delta*_max  (> 1: stone-stone)")
            a.set_ylabel("normal force (N)")
            a.grid(alpha=0.3)
            fig.tight_layout()
            fig.savefig(os.path.join(out, "contact_scatter.png"), dpi=110)
    print(f"[plot] figures written to {out}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
