// The thesis's findings (chapters 4-5) as trends with numbers, on reduced samples (216
// particles in a 0.055 m box: the thesis's particle density) run from the shipped decks
// under inputs/thesis/. Full-size figures are in bench/thesis_lab and
// docs/thesis-reproduction.md.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/micro/io/deck_fixture.h"

namespace fe2dem {
namespace {

using test::DeckTest;

const std::string kDecks = std::string(FE2DEM_SOURCE_DIR) + "/inputs/thesis/";
const std::vector<std::string> kSmall = {"sample.generate.count=216", "boundary.walls.box=[0.055,0.055,0.055]"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Swelling 2, automated (section 4.2.2): the accepted trial's relaxed pressure is p_ref
// within the tolerance, the recorded run reproduces it, and - Table 5 - the volume
// fraction at p_ref grows with k1 (thesis: 0.446 -> 0.540 for k1 = 10 -> 40).
TEST_F(DeckTest, Swelling2ReachesTheRelaxedPressureAndDensityGrowsWithK1) {
  double nu[2];
  int k = 0;
  for (const char* k1 : {"10", "40"}) {
    const nlohmann::json s = run(kDecks + "prep_swelling2.yaml", std::string("k1_") + k1, "",
                                 with(kSmall, {std::string("species.particle.normal.k1=") + k1,
                                               "stages[0].duration=5", "stages[1].duration=0.5"}));
    const nlohmann::json& st = s["stages"][0];
    const nlohmann::json& last = st["relaxed_pressure_search"].back();
    const double target = st["relaxed_pressure_target_Pa"].get<double>();
    EXPECT_NEAR(target, 6e3, 1e-6);
    EXPECT_NEAR(last["relaxed_pressure_Pa"].get<double>() / target, 1.0, 0.02) << k1;
    EXPECT_DOUBLE_EQ(last["volume_fraction"].get<double>(), st["grown_to_volume_fraction"].get<double>());
    // The recorded run grows to the accepted fraction (one growth step of overshoot at most).
    EXPECT_NEAR(st["volume_fraction"].get<double>(), st["grown_to_volume_fraction"].get<double>(), 1e-4);
    nu[k++] = st["volume_fraction"].get<double>();
  }
  EXPECT_GT(nu[1], nu[0] + 0.03) << "nu0(k1=10) = " << nu[0] << ", nu0(k1=40) = " << nu[1];
}

// Fig. 15: at the same relaxed pressure, lower preparation friction packs denser.
TEST_F(DeckTest, LowerPreparationFrictionGivesADenserSample) {
  double nu[2];
  int k = 0;
  for (const char* mu : {"0.1", "0.4"}) {
    const nlohmann::json s = run(kDecks + "prep_swelling2.yaml", std::string("mu_") + mu, "",
                                 with(kSmall, {std::string("species.particle.sliding.mu=") + mu,
                                               "stages[0].duration=5", "stages[1].duration=0.5"}));
    nu[k++] = s["stages"][0]["volume_fraction"].get<double>();
  }
  EXPECT_GT(nu[0], nu[1] + 0.01) << "nu0(mu=0.1) = " << nu[0] << ", nu0(mu=0.4) = " << nu[1];
}

// Section 4.3 on one prepared sample (512 particles: with 216 the box is 9 diameters
// tall and the top/bottom difference drowns in the sample's own unevenness): a soft
// region below eps_vol = 0.1 and a stiff one above; higher test friction raises the
// stress and the elastic recovery; the top half compacts more than the bottom (centre of
// mass above the homogeneous one).
TEST_F(DeckTest, CompactionRegionsFrictionAndTopHalf) {
  run(kDecks + "prep_swelling2.yaml", "prep", "",
      {"sample.generate.count=512", "boundary.walls.box=[0.0731,0.0731,0.0731]", "stages[0].duration=6",
       "stages[1].duration=0.5"});
  const std::string sample = (dir_ / "prep" / "final.h5").string();
  nlohmann::json c[2];
  int k = 0;
  for (const char* mu : {"0.1", "0.4"}) {
    const nlohmann::json s = run(
        kDecks + "compaction_swelling2.yaml", std::string("mu_") + mu, "",
        {"sample={from: " + sample + "}", "boundary.walls={}",
         std::string("stages=[{name: compaction, duration: 5, species: {particle: {sliding: {mu: ") + mu +
             "}}, wall: {sliding: {mu: " + mu +
             "}}}, walls: {top: {sinusoid: {amplitude: 0.0146, period: 5}}}, analysis: compaction}]",
         "run.contact_scatter=false", "run.snapshot_every=0"});
    c[k++] = s["stages"][0]["compaction"];
  }
  for (const nlohmann::json& r : c) {
    EXPECT_NEAR(r["volumetric_strain_max"].get<double>(), 0.2, 1e-3);
    EXPECT_GT(r["stiff_region_secant_modulus_Pa"].get<double>(), 3 * r["soft_region_secant_modulus_Pa"].get<double>());
    EXPECT_GT(r["com_z_excess_at_max_m"].get<double>(), 0.0);
  }
  // Thesis Fig. 19/30: friction scales the curve up; Fig. 20: more recovery. Here x2.7
  // and 0.034 vs 0.015.
  EXPECT_GT(c[1]["stress_bottom_max_Pa"].get<double>(), 1.5 * c[0]["stress_bottom_max_Pa"].get<double>());
  EXPECT_GT(c[1]["elastic_recovery"].get<double>(), 1.3 * c[0]["elastic_recovery"].get<double>());
}

}  // namespace
}  // namespace fe2dem
