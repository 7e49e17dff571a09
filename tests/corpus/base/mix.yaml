# Base of the malformed-input corpus (tests/corpus): the thesis Table 3 dense mix recipe.
# Masses in kg (the table's grams / 1000), densities in kg/m^3, sieve sizes in m.
name: dense_bitumen
source: "thesis Table 3"
printed_total_mass: 1.000                          # the table's "Total 1000 gr"
mold: {diameter: 0.1125, stamp_mass: 5.277}        # thesis section 2.1
press: {speed: 0.87e-3, sample_height: 0.0586}      # v_press (section 2.1), l0 (Table 1)
stone_min_size: 2.0e-3                              # aggregate > 2 mm are DEM particles (section 2.5)
particle_count: 1331                                # N of section 2.5
components:
  - {name: bitumen 70/100, role: binder, mass: 0.08510, density: 1022}
  - {name: filler BSH 40, role: filler, mass: 0.1063, density: 2700}
  - {name: coarse sand, role: filler, mass: 0.1384, density: 2640}
  - {name: aggregate < 2.0 mm, role: aggregate, sieve: [0, 2.0e-3], mass: 0.0245, density: 2638}
  - {name: aggregate 2.0-5.6 mm, role: aggregate, sieve: [2.0e-3, 5.6e-3], mass: 0.3469, density: 2638}
  - {name: aggregate 5.6-8.0 mm, role: aggregate, sieve: [5.6e-3, 8.0e-3], mass: 0.4673, density: 2638}
  - {name: aggregate 8.0-11.2 mm, role: aggregate, sieve: [8.0e-3, 11.2e-3], mass: 0.0666, density: 2638}
