# Triaxial test (thesis section 6.3, Figs. 37-39, eq. 42): the sample is prepared by
# pressure control at p_ref (here 6e3 Pa; the thesis also used 6e4 and 6e5 Pa, see
# sweeps/triaxial_pressures.yaml), then the four side walls are held at p_ref by a servo,
# the bottom is fixed and the top wall moves down at constant speed (0.0002 x_u/t_u =
# 0.063 m/s, axial strain ~0.2 over 100 t_u; 5 times faster, the drag of the background
# damping on the moving particles doubles the top-wall stress over the bottom one). The side servo's gain is fixed by
# stress_scale = 6e3 Pa whatever p_ref (rate 0.02: 1e-4 m/(s Pa), below the stability
# limit ~1/(dt x wall stiffness per area)), so the lateral stress is held within ~1e3 Pa
# at every p_ref. k1 = 30e5 N/m; mu = 0.2 in preparation and
# 0.1 in the test. Outputs: triaxial.csv (sigma_1, sigma_3, p = (sigma_1 + 2 sigma_3)/3,
# q = sigma_1 - sigma_3, q/p vs axial strain) and M = q/p at the critical state in
# summary.json, from the wall stresses (the thesis's way) and from the particles'
# Love-Weber stress (free of wall friction, adhesion and drag). Thesis units (t_u = sqrt(1e-5) s; stress unit 1e5 Pa: p_ref = 0.06).
#
# run: fe2dem dem inputs/thesis/triaxial.yaml --out out/triaxial
# test: --set sample.generate.count=216 --set boundary.walls.box=[0.055,0.055,0.055] --set stages[1].duration=0.5 --set stages[2].duration=2 --set stages[3].duration=0.5 --set stages[4].duration=4 --set stages[4].walls.top.velocity=0.001
# expect: volume_fraction_final = 0.4449690259 +- 0.0001%
# expect: final.pressure_Pa = 18196.31158 +- 0.0001%
# expect: stress_bottom_max_Pa = 694041.524 +- 0.0001%
units: {system: thesis, time_unit: 3.16227766016838e-3}
species:
  particle:
    density: 2000
    normal: {law: luding, k1: 30, k2_max: 100, kc: 20, phi: 0.1, gamma: 0.001}
    sliding: {k: 20, mu: 0.2, gamma: 0.01}
  wall: {same_as: particle}
background_damping: {translation: 0.01, rotation: 0.01}
boundary:
  walls: {box: [0.1, 0.1, 0.1]}
sample:
  generate: {count: 1331, radius: {uniform: [0.001, 0.0045]}, speed: 0.1, seed: 1}
stages:
  - name: swelling
    duration: 3.5
    growth: {rate: 0.1, until_volume_fraction: 0.425}
  - name: relaxation
    duration: 1
  - name: pressure control
    duration: 12
    walls:
      all: {servo: {stress: 0.06, rate: 0.005}}
    background_damping: {translation: 0.0001, rotation: 0.0001}
  - name: relaxation at p_ref
    duration: 4
    walls:
      all: {servo: {stress: 0.06, rate: 0.0005}}
  - name: triaxial
    duration: 100
    species:
      particle: {sliding: {mu: 0.1}}
      wall: {sliding: {mu: 0.1}}
    walls:
      sides: {servo: {stress: 0.06, rate: 0.02, stress_scale: 0.06}}
      top: {velocity: 0.0002}
    analysis: triaxial
run: {dt: 1.0e-4, record_every: 500}
