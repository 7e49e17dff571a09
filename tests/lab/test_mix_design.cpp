// Mix design (thesis section 2.5) and the laboratory-table checks: Table 4 from the
// recipes of Tables 2 and 3, Table 1's mass conservation, closed forms, planted errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "base/error.h"
#include "lab/mix_design.h"
#include "lab/mold_check.h"

namespace fe2dem {
namespace {

namespace fs = std::filesystem;
const fs::path kSource(FE2DEM_SOURCE_DIR);
const fs::path kData = kSource / "data" / "thesis";

std::string recipe(const std::string& name) { return (kSource / "inputs" / "mixes" / (name + ".yaml")).string(); }

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("fe2dem_mix_" + name);
  std::ofstream(p) << text;
  return p;
}

// One stone class of equal spheres and one binder: every output has a closed form.
TEST(MixDesign, ClosedFormsForOneSizeAndOneBinder) {
  const fs::path p = write_file("mono.yaml", R"(
name: mono
mold: {diameter: 0.1, stamp_mass: 5}
press: {speed: 1.0e-3, sample_height: 0.05}
components:
  - {name: binder, role: binder, mass: 0.1, density: 1000}
  - {name: stones, role: aggregate, sieve: [0.01, 0.01], mass: 0.9, density: 2500}
)");
  const MixDesign d = design_mix(read_recipe(p.string()));
  const double va = 0.9 / 2500, vm = 0.1 / 1000;
  EXPECT_NEAR(d.rho_solid, 1.0 / (va + vm), 1e-9);
  const double per_stone = std::numbers::pi / 6 * 1e-6;
  EXPECT_NEAR(d.particle_count_estimate, va / per_stone, 1e-9);
  EXPECT_EQ(d.particle_count, std::llround(va / per_stone));
  // phi = 1 - (V_a / (V_a + V_m))^(1/3) whatever N; a_s from V_a / N (eq. 4).
  EXPECT_NEAR(d.phi, 1 - std::cbrt(va / (va + vm)), 1e-12);
  EXPECT_NEAR(d.stone_radius, std::cbrt(3 * va / d.particle_count / (4 * std::numbers::pi)), 1e-15);
  EXPECT_NEAR(d.p_ref, (5 + 1.0) * 9.81 / (std::numbers::pi * 0.0025), 1e-9);
  EXPECT_NEAR(*d.strain_rate, 1e-3 / 0.05, 1e-15);
}

TEST(MixDesign, RecipeErrorsNameTheKey) {
  const fs::path p = write_file("bad.yaml", R"(
name: bad
mold: {diameter: 0.1}
components:
  - {name: stones, role: aggregate, mass: 0.9, density: 2500}
)");
  try {
    read_recipe(p.string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sieve"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
  }
}

// Table 4 from the recipes of Tables 2 and 3 as printed. The bitumen rows come out; the
// oil rows do not with the printed oil density 944 kg/m^3 - they follow from the thesis
// appendix's data-sheet value 994.4 kg/m^3 (open oil: both values; dense oil: phi, with
// rho_solid printed 1.3 kg/m^3 above what any density that gives phi yields).
TEST(MixDesign, ThesisTable4) {
  const fs::path table = kData / "table4_solid_density_phi.csv";
  const std::vector<PrintedMixRow> rows = read_mix_table(table.string());
  ASSERT_EQ(rows.size(), 4u);
  for (const PrintedMixRow& row : rows) {
    const MixRecipe r = read_recipe(recipe(row.mixture));
    const MixTableCheck c = check_mix_row(r, row);
    const bool oil = row.mixture.find("oil") != std::string::npos;
    SCOPED_TRACE(row.mixture + ": " + c.explanation);
    EXPECT_EQ(c.rho_consistent, !oil);
    EXPECT_EQ(c.phi_consistent, !oil);
    if (!oil) {
      EXPECT_NEAR(c.rho_computed, row.rho_solid, 0.5);
      EXPECT_NEAR(c.phi_computed, row.phi, 5e-5);
      continue;
    }
    ASSERT_FALSE(c.substitutions.empty());
    const ReferenceSubstitution& s = c.substitutions.front();
    EXPECT_EQ(s.component, "SAE oil");
    EXPECT_DOUBLE_EQ(s.density, 994.4);
    EXPECT_TRUE(s.phi_consistent);
    if (row.mixture == "open_oil") {
      EXPECT_TRUE(s.rho_consistent);
    } else {
      EXPECT_FALSE(s.rho_consistent);
      EXPECT_NEAR(s.rho_solid - row.rho_solid, -1.32, 0.05);
    }
    EXPECT_NE(c.explanation.find("994.4"), std::string::npos);
  }
}

// A planted error: a recipe whose filler density is wrong against a table computed with
// the right one. The diagnosis brackets the right density for that component.
TEST(MixDesign, PlantedDensityErrorIsBracketed) {
  const MixRecipe truth = read_recipe(recipe("open_bitumen"));
  const MixDesign d = design_mix(truth);
  MixRecipe wrong = truth;
  for (MixComponent& c : wrong.components)
    if (c.name == "filler BSH 60") c.density = 2300;
  PrintedMixRow row{"open_bitumen", std::round(d.rho_solid), std::round(d.phi * 1e4) / 1e4, 0, 4};
  const MixTableCheck c = check_mix_row(wrong, row);
  EXPECT_FALSE(c.rho_consistent && c.phi_consistent);
  bool found = false;
  for (const DensityExplanation& e : c.explanations) {
    if (e.component != "filler BSH 60") continue;
    found = true;
    ASSERT_TRUE(e.explains_both);
    ASSERT_TRUE(e.rho_interval && e.phi_interval);
    EXPECT_LE((*e.rho_interval)[0], 2493);
    EXPECT_GE((*e.rho_interval)[1], 2493);
    EXPECT_LE((*e.phi_interval)[0], 2493);
    EXPECT_GE((*e.phi_interval)[1], 2493);
  }
  EXPECT_TRUE(found);
}

// The open mixture's stones (> 2 mm, diameters uniform within each sieve class) number
// about 1340 - the thesis's N = 1331 - and with N = 1331 the particle radius a = a_s +
// delta* is 4.19 mm, the DEM mean radius of Table 6 (4 mm) within 5 %.
TEST(MixDesign, OpenMixParticleCountAndRadius) {
  const MixDesign d = design_mix(read_recipe(recipe("open_bitumen")));
  EXPECT_NEAR(d.particle_count_estimate, 1331, 0.02 * 1331);
  EXPECT_EQ(d.particle_count, 1331);
  EXPECT_NEAR(d.particle_radius, 4e-3, 0.05 * 4e-3);
  // Eq. 5 with the mold's real area (112.5 mm diameter): 6.2e3 Pa, the thesis's ~6e3 Pa.
  EXPECT_NEAR(d.p_ref, 6.0e3, 0.05 * 6e3);
}

// Table 1: nu0 l0 = nu_f l_f in the rigid mold. Rows 1, 2, 7, 8 conserve mass within the
// printed digits; rows 4 and 5 (open bitumen, open oil) are off by +5.3 % and -5.3 %;
// rows 3 and 6 by ~0.6 % (twice the rounding), their printed compaction following the
// volume fractions instead of the heights.
TEST(MoldCheck, ThesisTable1) {
  const fs::path table = kData / "table1_lab_compaction.csv";
  const MoldCheck c = check_mold_table(table.string());
  ASSERT_EQ(c.rows.size(), 8u);
  const bool expect_ok[8] = {true, true, false, false, false, false, true, true};
  for (int k = 0; k < 8; ++k) EXPECT_EQ(c.rows[k].consistent, expect_ok[k]) << c.rows[k].explanation;
  EXPECT_EQ(c.n_inconsistent, 4);
  EXPECT_NEAR(c.rows[3].mass_ratio_minus_one, 0.053, 0.001);
  EXPECT_NEAR(c.rows[4].mass_ratio_minus_one, -0.053, 0.001);
  EXPECT_EQ(c.rows[2].printed_compaction_follows, "volume fractions");
  EXPECT_EQ(c.rows[5].printed_compaction_follows, "volume fractions");
}

TEST(MoldCheck, RowArithmetic) {
  MoldRow r{"x", 100.0, 0.600, 0.750, 80.0, 20.0, 1, 3, 1};
  const MoldRowCheck c = check_mold_row(r);
  EXPECT_TRUE(c.consistent);
  EXPECT_NEAR(c.mass_ratio_minus_one, 0.0, 1e-12);
  EXPECT_EQ(c.printed_compaction_follows, "both");
  r.nu_final = 0.800;  // 6.7 % more solid after than before
  EXPECT_FALSE(check_mold_row(r).consistent);
  EXPECT_NEAR(check_mold_row(r).nu_final_from_heights, 0.75, 1e-12);
}

}  // namespace
}  // namespace fe2dem
