#!/usr/bin/python3
"""Figure of a continuum diagnosis (`fe2dem diagnose` on a dataset with `paths`),
DIR/curves.png: per path and channel, the measured stress (or the triaxial's volumetric
strain), the material as calibrated, the refitted baseline and the extended model (the
cause's) against the strain (stresses on a log scale; a stress-controlled path as p
against its volumetric strain).
Usage: plot_continuum_diagnosis.py DIR"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(d):
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    rows = list(csv.DictReader(open(os.path.join(d, "curves.csv"))))
    panels = []
    for r in rows:
        if (r["path"], r["channel"]) not in panels:
            panels.append((r["path"], r["channel"]))
    fig, axes = plt.subplots(1, len(panels), figsize=(4.6 * len(panels), 4.2), squeeze=False)
    cause = s["cause"]
    named = any(c["name"] == cause for c in s["candidates"])
    styles = [("measured_Pa", "measured", dict(color="k", lw=2.2)),
              ("calibrated_Pa", "as calibrated", dict(color="0.55", ls="--")),
              ("baseline_Pa", "baseline refitted", dict(color="tab:blue")),
              ("extended_Pa", f"extended: {cause}", dict(color="tab:red"))]
    for ax, (path, channel) in zip(axes[0], panels):
        sel = [r for r in rows if r["path"] == path and r["channel"] == channel]
        strain = [float(r["strain"]) for r in sel]
        is_strain = channel == "volumetric_strain"  # the triaxial's dilatancy: linear, no unit
        # Under stress control the abscissa is p: drawn as p against the strain.
        stress_control = sel[0]["kind"] == "isotropic_stress"
        for col, label, st in styles:
            if col == "extended_Pa" and not named:
                continue
            values = [float(r[col]) if is_strain else max(float(r[col]), 1.0) / 1e6 for r in sel]
            if stress_control:
                ax.plot(values, [x / 1e6 for x in strain], label=label, **st)
            else:
                ax.plot(strain, values, label=label, **st)
        if stress_control:
            ax.set_xlabel("volumetric strain (compaction positive)")
            ax.set_ylabel("p (MPa)")
        elif is_strain:
            ax.set_ylabel("volumetric strain (compaction positive)")
        else:
            peak = max(float(r["measured_Pa"]) for r in sel) / 1e6
            ax.set_yscale("log")
            ax.set_ylim(peak * 1e-3, peak * 3)
            ax.set_ylabel(f"{channel} (MPa)")
        if not stress_control:
            ax.set_xlabel("strain")
        ax.set_title(f"{path} ({sel[0]['kind']})")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.suptitle(f"{s['name']}: cause {cause}")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "curves.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])
