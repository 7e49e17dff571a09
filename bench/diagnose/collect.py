#!/usr/bin/python3
"""Collects bench/diagnose cases into WORK/results.json and prints a table.
Usage: collect.py WORK"""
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
            "cause_intervals": {k: v["interval_2se"] for k, v in s["cause_parameters"].items()}}
        r = out[name]
        print(f"{name:22s} hidden {r['hidden']:18s} cause {r['cause']:26s} gain {100 * r['heldout_gain']:5.1f} %  "
              f"{r['cause_parameters']}  separable {r['separable']}  {r['wall_s']:.0f} s  particles {r['particles']}")
    json.dump(out, open(os.path.join(work, "results.json"), "w"), indent=1)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
