#!/usr/bin/python3
"""Reads the fe2dem and LAMMPS outputs of bench/dem_vs_lammps and prints the pressure of
both along the compression and their agreement, and the best throughput of each code
over the repeated rounds. Usage: compare.py WORK_DIR ROUNDS"""
import csv
import json
import re
import sys

work, rounds = sys.argv[1], int(sys.argv[2])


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


def rate(loop):
    seconds, _, steps, atoms = loop
    return steps * atoms / seconds


with open(f"{work}/fe2dem_1/timeseries.csv") as f:
    fe = [(int(float(r["step"])), float(r["pressure_Pa"]), float(r["coordination_number"]),
           float(r["volume_fraction"])) for r in csv.DictReader(f)]
l1, _ = lammps(f"{work}/lammps_1_1.log")
lp = {int(r[0]): r[2] for r in l1}
fe_rates = [json.load(open(f"{work}/fe2dem_{r}/summary.json"))["particle_steps_per_s"]
            for r in range(1, rounds + 1)]
l1_rates = [rate(lammps(f"{work}/lammps_1_{r}.log")[1]) for r in range(1, rounds + 1)]
l2_rates = [rate(lammps(f"{work}/lammps_2_{r}.log")[1]) for r in range(1, rounds + 1)]

print("step     fe2dem_p_Pa     lammps_p_Pa     rel_diff   Z_fe2dem  nu")
diffs = []
for step, p, z, nu in fe:
    if step in lp:
        d = (p - lp[step]) / max(abs(lp[step]), 1e-300)
        diffs.append((step, p, lp[step], d))
        print(f"{step:6d} {p:15.6e} {lp[step]:15.6e} {d:+10.2e} {z:9.3f} {nu:7.4f}")
# Band: both codes start from the same state with the same law and follow the same
# trajectory until round-off and the small differences of formulation grow (LAMMPS: full
# radii as lever arms and no affine velocity in the dashpots; fe2dem: radii less half the
# overlap, affine streaming); the pressure then differs by the packing's configurational
# scatter. 1% is the band.
band = 0.01
worst = max(abs(d[3]) for d in diffs)
final = diffs[-1]
ok = worst <= band
print(f"final pressure: fe2dem {final[1]:.6e} Pa, LAMMPS {final[2]:.6e} Pa, relative difference {final[3]:+.3e}")
print(f"largest relative difference along the path: {worst:.3e} (band {band:.0e}): {'AGREE' if ok else 'DISAGREE'}")
print(f"mean coordination number at the end (fe2dem): {fe[-1][2]:.3f}, volume fraction {fe[-1][3]:.4f}")
print("rounds (particle-steps/s): fe2dem " + ", ".join(f"{r:.3e}" for r in fe_rates)
      + "; LAMMPS " + ", ".join(f"{r:.3e}" for r in l1_rates)
      + "; LAMMPS 2 ranks " + ", ".join(f"{r:.3e}" for r in l2_rates))
print(f"fe2dem_particle_steps_per_s: {max(fe_rates):.4e}")
print(f"lammps_particle_steps_per_s: {max(l1_rates):.4e}")
print(f"ratio: {max(fe_rates) / max(l1_rates):.3f}")
print(f"lammps_2rank_particle_steps_per_s: {max(l2_rates):.4e}")
print("fe2dem_2core_particle_steps_per_s: n/a (fe2dem runs one thread in this version)")
sys.exit(0 if ok else 1)
