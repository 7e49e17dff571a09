# Benchmark packing for bench/dem_vs_lammps: 1331 polydisperse spheres in a periodic
# cube, swollen without friction to nu = 0.68 (final diameters about 3-13.5 mm), then
# relaxed. Linear spring-dashpot, k = 1e7 N/m, dt = 2e-7 s (SI units).
#
# run: fe2dem dem bench/dem_vs_lammps/prepare.yaml --out WORK/prep
units: {system: SI}
species:
  particle:
    density: 2000
    normal: {law: linear, k: 1.0e7, gamma: 2.0}
background_damping: {translation: 0.05, rotation: 0.05}
boundary:
  periodic: {box: [0.0941, 0.0941, 0.0941]}
sample:
  generate: {count: 1331, radius: {uniform: [0.00094, 0.00425]}, speed: 0.0, seed: 11}
stages:
  - name: swelling
    duration: 0.012
    growth: {rate: 50, until_volume_fraction: 0.68}
  - name: relaxation
    duration: 0.003
run: {dt: 2.0e-7, record_every: 2500}
