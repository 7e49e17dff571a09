#!/usr/bin/python3
"""Reads the fe2dem and LAMMPS outputs of bench/dem_vs_lammps and prints the pressure of
both along the compression, the agreement at the end against the band of pressure
fluctuations, and the throughputs. Usage: compare.py WORK_DIR"""
import csv
import json
import re
import sys

work = sys.argv[1]
n = 1331


def lammps(log):
    rows, loop = [], None
    cols = None
    with open(log) as f:
        for line in f:
            s = line.split()
            if s[:2] == ["Step", "Time"]:
                cols = s
                continue
            if cols and len(s) == len(cols):
                try:
                    rows.append([float(v) for v in s])
                    continue
                except ValueError:
                    pass
            if cols and line.startswith("Loop time"):
                m = re.match(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", line)
                loop = (float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4)))
                cols = None
    return rows, loop


summary = json.load(open(f"{work}/fe2dem/summary.json"))
with open(f"{work}/fe2dem/timeseries.csv") as f:
    fe = [(int(float(r["step"])), float(r["pressure_Pa"]), float(r["coordination_number"]),
           float(r["volume_fraction"])) for r in csv.DictReader(f)]
l1, loop1 = lammps(f"{work}/lammps_1.log")
l2, loop2 = lammps(f"{work}/lammps_2.log")
lp = {int(r[0]): r[2] for r in l1}

print("step     fe2dem_p_Pa     lammps_p_Pa     rel_diff   Z_fe2dem  nu")
diffs = []
for step, p, z, nu in fe:
    if step in lp:
        d = (p - lp[step]) / max(abs(lp[step]), 1e-300)
        diffs.append((step, p, lp[step], d))
        print(f"{step:6d} {p:15.6e} {lp[step]:15.6e} {d:+10.2e} {z:9.3f} {nu:7.4f}")
# Statistical band: the step-to-step scatter of the pressure over the last half (a
# packing's pressure fluctuates as contacts open and close) plus 1% for the small
# differences of formulation (LAMMPS: full radii as lever arms, no affine velocity in
# the dashpots; fe2dem: radii minus half the overlap, affine streaming).
half = [d for d in diffs if d[0] >= diffs[-1][0] / 2]
import statistics

rel_scatter = statistics.pstdev([b[1] / a[1] - 1 for a, b in zip(half, half[1:])]) if len(half) > 2 else 0.0
band = 2 * rel_scatter + 0.01
final = diffs[-1]
ok = abs(final[3]) <= band
print(f"final pressure: fe2dem {final[1]:.6e} Pa, LAMMPS {final[2]:.6e} Pa, relative difference {final[3]:+.3e}"
      f" (band {band:.3e}): {'AGREE' if ok else 'DISAGREE'}")
print(f"mean coordination number at the end (fe2dem): {fe[-1][2]:.3f}, volume fraction {fe[-1][3]:.4f}")
fe_rate = summary["particle_steps_per_s"]
l_rate = loop1[2] * loop1[3] / loop1[0]
l2_rate = loop2[2] * loop2[3] / loop2[0]
print(f"fe2dem_particle_steps_per_s: {fe_rate:.4e}")
print(f"lammps_particle_steps_per_s: {l_rate:.4e}")
print(f"ratio: {fe_rate / l_rate:.3f}")
print(f"lammps_2rank_particle_steps_per_s: {l2_rate:.4e}")
sys.exit(0 if ok else 1)
