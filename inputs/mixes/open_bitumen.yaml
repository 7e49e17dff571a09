# Open asphalt with hot bitumen 70/100: thesis Table 2, bitumen column.
# run: fe2dem mix inputs/mixes/open_bitumen.yaml --out out/mix_open_bitumen
# expect: mixtures[0].rho_solid_kg_m3 = 2431.61233 +- 0.0001%
# expect: mixtures[0].phi = 0.08880444315 +- 0.0001%
# Masses in kg (the table's grams / 1000), densities in kg/m^3, sieve sizes in m.
name: open_bitumen
source: "thesis Table 2"
printed_total_mass: 1.000                          # the table's "Total 1000 gr"
mold: {diameter: 0.1125, stamp_mass: 5.277}        # thesis section 2.1
press: {speed: 0.87e-3, sample_height: 0.0639}      # v_press (section 2.1), l0 (Table 1)
stone_min_size: 2.0e-3                              # aggregate > 2 mm are DEM particles (section 2.5)
particle_count: 1331                                # N of section 2.5
components:
  - {name: bitumen 70/100, role: binder, mass: 0.05213, density: 1022}
  - {name: filler BSH 60, role: filler, mass: 0.04313, density: 2493}
  - {name: coarse sand, role: filler, mass: 0.08076, density: 2640}
  - {name: aggregate < 2.0 mm, role: aggregate, sieve: [0, 2.0e-3], mass: 0.00322, density: 2638}
  - {name: aggregate 2.0-5.6 mm, role: aggregate, sieve: [2.0e-3, 5.6e-3], mass: 0.05867, density: 2638}
  - {name: aggregate 5.6-8.0 mm, role: aggregate, sieve: [5.6e-3, 8.0e-3], mass: 0.16796, density: 2638}
  - {name: aggregate 8.0-11.2 mm, role: aggregate, sieve: [8.0e-3, 11.2e-3], mass: 0.33213, density: 2638}
  - {name: aggregate 11.2-16.0 mm, role: aggregate, sieve: [11.2e-3, 16.0e-3], mass: 0.24000, density: 2638}
  - {name: aggregate 16.0-22.4 mm, role: aggregate, sieve: [16.0e-3, 22.4e-3], mass: 0.02199, density: 2638}
