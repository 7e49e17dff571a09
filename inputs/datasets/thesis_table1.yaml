# The thesis's own measurements (Table 1, section 2.3): final states of uniaxial compactions
# in the rigid mold (inner diameter 112.5 mm) pressed at 0.87 mm/s until the press's 50 kN
# limit (the double-height sample 8 first reached the 30 mm stroke and was pressed again:
# two load steps). Heights and volume fractions as printed (heights in m here), including
# any inconsistencies: the diagnosis reports them as findings (mass conservation nu l in a
# rigid mold, the printed compaction against heights and fractions). The stress-strain
# curves (Figs. 6, 8, 9) are not transcribed, so no model is fitted to this dataset.
# run: fe2dem diagnose inputs/datasets/thesis_table1.yaml --out out/diagnose_table1
# expect: n_inconsistent = 4 +- 0
name: thesis_table1
source: "thesis Table 1 (data/thesis/table1_lab_compaction.csv)"
tests:
  - {name: aggregate_0pct_oil, mold_diameter: 0.1125, l0: 0.0691, initial_volume_fraction: 0.552, press_speed: 0.87e-3,
     final: {height: 0.0619, volume_fraction: 0.616, compaction_percent: 10.5}, stop: {force: 50000}}
  - {name: aggregate_2.5pct_oil, mold_diameter: 0.1125, l0: 0.0722, initial_volume_fraction: 0.563, press_speed: 0.87e-3,
     final: {height: 0.0644, volume_fraction: 0.632, compaction_percent: 10.8}, stop: {force: 50000}}
  - {name: aggregate_7.5pct_oil, mold_diameter: 0.1125, l0: 0.0773, initial_volume_fraction: 0.588, press_speed: 0.87e-3,
     final: {height: 0.0656, volume_fraction: 0.697, compaction_percent: 15.6}, stop: {force: 50000}}
  - {name: open_bitumen, mold_diameter: 0.1125, l0: 0.0639, initial_volume_fraction: 0.623, press_speed: 0.87e-3,
     final: {height: 0.0543, volume_fraction: 0.772, compaction_percent: 15.0}, stop: {force: 50000}, mixture: ../mixes/open_bitumen.yaml}
  - {name: open_oil, mold_diameter: 0.1125, l0: 0.0667, initial_volume_fraction: 0.647, press_speed: 0.87e-3,
     final: {height: 0.0537, volume_fraction: 0.761, compaction_percent: 19.4}, stop: {force: 50000}, mixture: ../mixes/open_oil.yaml}
  - {name: dense_bitumen, mold_diameter: 0.1125, l0: 0.0586, initial_volume_fraction: 0.724, press_speed: 0.87e-3,
     final: {height: 0.0503, volume_fraction: 0.848, compaction_percent: 14.6}, stop: {force: 50000}, mixture: ../mixes/dense_bitumen.yaml}
  - {name: dense_oil, mold_diameter: 0.1125, l0: 0.0606, initial_volume_fraction: 0.696, press_speed: 0.87e-3,
     final: {height: 0.0490, volume_fraction: 0.862, compaction_percent: 19.2}, stop: {force: 50000}, mixture: ../mixes/dense_oil.yaml}
  - {name: dense_oil_double_height, mold_diameter: 0.1125, l0: 0.1220, initial_volume_fraction: 0.695, press_speed: 0.87e-3,
     final: {height: 0.0977, volume_fraction: 0.867, compaction_percent: 19.9}, stop: {force: 50000}, mixture: ../mixes/dense_oil.yaml, load_steps: 2}
