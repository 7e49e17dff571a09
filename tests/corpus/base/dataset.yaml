# Base of the malformed-input corpus (tests/corpus): a dataset of final states (the form of
# the thesis's Table 1, two rows) that `diagnose` checks for consistency.
name: corpus_base
source: "thesis Table 1, two rows"
tests:
  - {name: aggregate_0pct_oil, mold_diameter: 0.1125, l0: 0.0691, initial_volume_fraction: 0.552, press_speed: 0.87e-3,
     final: {height: 0.0619, volume_fraction: 0.616, compaction_percent: 10.5}, stop: {force: 50000}}
  - {name: dense_oil_double_height, mold_diameter: 0.1125, l0: 0.1220, initial_volume_fraction: 0.695, press_speed: 0.87e-3,
     final: {height: 0.0977, volume_fraction: 0.867, compaction_percent: 19.9}, stop: {force: 50000}, load_steps: 2}
