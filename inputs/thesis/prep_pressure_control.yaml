# Preparation "pressure control" (thesis section 4.2.3, Figs. 17-18, Table 5): swelling to
# the low volume fraction nu = 0.425 and relaxation, then all six walls are servo-driven
# inward (outward when above target) to the wall pressure p_ref = 6e3 Pa (eq. 5), then
# held at p_ref by a slower servo while the sample comes to rest (the prepared state is
# at rest under p_ref; with the walls fixed instead it would keep losing pressure to
# slow rearrangements: 5.7e3 -> 1.7e3 Pa in 2 t_u at k1 = 20). As in the thesis
# ("a slight adaptation in parameters was necessary": the background damping made the
# sample over-damped), the background damping is lowered 100-fold while the walls
# travel: with the Table 6 value the viscous drag on the particles pushed by the walls
# alone carries p_ref at nu ~ 0.46, a state that falls apart once the walls stop. The
# servo rate is kept low enough for the wall stress to change by much less than p_ref per
# step (rate x L x dt x wall stiffness x contacts / area << p_ref); faster, the walls chatter.
# Table 6 parameters, k1 = 20, mu = 0.2, thesis units (t_u = sqrt(1e-5) s, stress unit
# 1e5 Pa: p_ref = 0.06). The final state (final.h5) is a prepared sample.
#
# run: fe2dem dem inputs/thesis/prep_pressure_control.yaml --out out/prep_pressure_control
# test: --set sample.generate.count=216 --set boundary.walls.box=[0.055,0.055,0.055] --set stages[1].duration=0.5 --set stages[2].duration=2 --set stages[3].duration=0.5
# expect: volume_fraction_final = 0.424297302 +- 0.0001%
# expect: final.pressure_Pa = 2420.608557 +- 0.0001%
# expect: stress_bottom_max_Pa = 727029.5726 +- 0.0001%
units: {system: thesis, time_unit: 3.16227766016838e-3}
species:
  particle:
    density: 2000
    normal: {law: luding, k1: 20, k2_max: 100, kc: 20, phi: 0.1, gamma: 0.001}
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
run: {dt: 1.0e-4, record_every: 500}
