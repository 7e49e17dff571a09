# RVE stress probing (docs/fe2.md): a drained triaxial path on the periodic RVE - axial
# compression to 10 % while the lateral Cauchy stress is held at 1e5 Pa (mixed control:
# the lateral stretch is solved for with the RVE's condensed tangent at every step).
#
# run: fe2dem probe inputs/rve/probe_triaxial.yaml --out out/probe_triaxial
# test: --set 'rve.set=["sample.generate.count=100","boundary.periodic.box=[0.032,0.032,0.032]"]' --set path.steps=2 --set path.strain=0.01
# expect: trials.count = 31 +- 0
# expect: particles = 100 +- 0
rve:
  deck: sample.yaml
  inertial_number: 1.0e-2
  tangent: condensed
path: {kind: triaxial, strain: 0.1, steps: 20, lateral_stress: 1.0e5}
