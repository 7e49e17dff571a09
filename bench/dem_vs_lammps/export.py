#!/usr/bin/python3
"""Exports a fe2dem periodic checkpoint (final.h5) as packing.csv (fe2dem) and
packing.data (LAMMPS atom_style sphere) with the same positions and radii; prints the
cube side. Usage: export.py FINAL.h5 OUT_DIR"""
import sys

import h5py
import numpy as np

src, out = sys.argv[1], sys.argv[2]
with h5py.File(src, "r") as f:
    st = f["state"]
    x = np.array(st["particles/position"])
    r = np.array(st["particles/radius"])
    H = np.array(st["cell/H"]).reshape(3, 3)
if np.abs(H - np.diag(np.diag(H))).max() > 1e-15 or np.ptp(np.diag(H)) > 1e-15:
    sys.exit("export.py: expects a cubic periodic cell")
L = H[0, 0]
x = np.mod(x, L)  # wrap into [0, L)
with open(f"{out}/packing.csv", "w") as f:
    f.write("x_m,y_m,z_m,radius_m\n")
    for p, a in zip(x, r):
        f.write(f"{p[0]:.17g},{p[1]:.17g},{p[2]:.17g},{a:.17g}\n")
with open(f"{out}/packing.data", "w") as f:
    f.write("fe2dem benchmark packing\n\n")
    f.write(f"{len(r)} atoms\n1 atom types\n\n")
    f.write(f"0 {L:.17g} xlo xhi\n0 {L:.17g} ylo yhi\n0 {L:.17g} zlo zhi\n\nAtoms # sphere\n\n")
    for i, (p, a) in enumerate(zip(x, r), start=1):
        f.write(f"{i} 1 {2 * a:.17g} 2000 {p[0]:.17g} {p[1]:.17g} {p[2]:.17g}\n")
print(f"{L:.17g}")
