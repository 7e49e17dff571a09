#!/usr/bin/python3
"""Collects bench/diagnose cases into WORK/results.json and prints a table.
Usage: collect.py WORK"""
import csv
import json
import os
import sys


def main(work):
    out = {}
    for name in sorted(os.listdir(work)):
        s_path = os.path.join(work, name, "diagnosis", "summary.json")
        t_path = os.path.join(work, name, "data", "truth.json")
        if not os.path.exists(s_path):
            continue
        s, t = json.load(open(s_path)), json.load(open(t_path))
        wall = open(os.path.join(work, name, "wall_s")).read().strip()
        out[name] = {
            "hidden": t["mechanism"], "truth": {k: v for k, v in t.items() if k not in ("mechanism",)},
            "cause": s["cause"], "cause_parameters": {k: v["value"] for k, v in s["cause_parameters"].items()},
            "heldout_gain": s["heldout_gain"], "baseline_rmse_Pa": s["baseline_rmse"],
            "extended_rmse_Pa": s["extended_rmse"], "runner_up": s["runner_up"]["name"] if s["runner_up"] else None,
            "separable": s["separable"], "evaluations": s["evaluations"], "wall_s": float(wall),
            "particles": s["model"]["particles"],
            "model_noise": s.get("model_noise"),
            "cause_intervals": {k: v["interval_2se"] for k, v in s["cause_parameters"].items()},
            "candidates": {c["name"]: {"delta_bic": c.get("delta_bic"), "heldout_gain": c.get("heldout_gain"),
                                       "replicated_gain": c.get("replicated_gain")} for c in s["candidates"]}}
        r = out[name]
        print(f"{name:22s} hidden {r['hidden']:18s} cause {r['cause']:26s} gain {100 * r['heldout_gain']:5.1f} %  "
              f"{r['cause_parameters']}  separable {r['separable']}  {r['wall_s']:.0f} s  particles {r['particles']}")
    effect = {m: rate_effect(os.path.join(work, f"weak_rate_effect_{m}")) for m in ("with", "without")
              if os.path.exists(os.path.join(work, f"weak_rate_effect_{m}", "fast.csv"))}
    if effect:
        out["weak_rate_effect"] = effect
        print("weak rate effect (fast over slow stress - 1, noise-free):",
              ", ".join(f"{m} the mastic: mean {100 * e['mean']:.2f} %, last 10 points {100 * e['last10']:.2f} %"
                        for m, e in effect.items()))
    json.dump(out, open(os.path.join(work, "results.json"), "w"), indent=1)


def rate_effect(folder):
    """Fast over slow stress - 1, point by point (the two tests share their strains)."""
    def stress(name):
        rows = [r for r in csv.reader(open(os.path.join(folder, name))) if r and not r[0].startswith("#")][1:]
        return [float(r[1]) for r in rows]
    r = [f / s - 1 for f, s in zip(stress("fast.csv"), stress("slow.csv"))]
    return {"mean": sum(r) / len(r), "last10": sum(r[-10:]) / len(r[-10:])}


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
