# Benchmark deformation for bench/dem_vs_lammps: the exported packing (particles at rest,
# no contact history) compressed isotropically at a constant velocity gradient, with the
# law LAMMPS runs as pair_style granular hooke + tangential linear_history + damping
# velocity: f_n = k delta + gamma_n v_n, tangential spring k_t with gamma_t = 0.5 gamma_n,
# Coulomb mu = 0.5; background viscosity as LAMMPS's fix viscous (translation only).
# The bench script sets the packing file and the box with --set.
#
# run: bench/dem_vs_lammps/run
units: {system: SI}
species:
  particle:
    density: 2000
    normal: {law: linear, k: 1.0e7, gamma: 2.0}
    sliding: {k: 1.0e7, mu: 0.5, gamma: 1.0}
background_damping: {translation: 0.05}
boundary:
  periodic: {box: [0.0941, 0.0941, 0.0941]}
sample:
  particles: packing.csv
stages:
  - name: compression
    duration: 0.004
    cell:
      velocity_gradient: [[-0.4, 0, 0], [0, -0.4, 0], [0, 0, -0.4]]
run: {dt: 2.0e-7, record_every: 1000, skin: 0.0016}
