// Particle crushing: the split conserves mass and momentum and the fragments' initial
// overlap never pushes them apart; Weibull strengths with their size effect; crushing in
// a compacted packing lowers the stress, conserves the solid mass and stays at rest.
#include "micro/crushing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "lab/protocols.h"
#include "micro/io/deck.h"
#include "micro/measurements.h"
#include "micro/run.h"
#include "micro/system.h"
#include "tests/micro/helpers.h"

namespace fe2dem {
namespace {

ContactLaw law() {
  ContactLaw l;
  l.normal = {2e6, 1e7, 2e6, 0.1, 0.3};
  l.sliding = {2e6, 0.2, 0.2, 3.0};
  return l;
}

TEST(Crushing, SplitConservesMassAndMomentumAndTheFragmentsDoNotRepel) {
  System s = test::head_on(law(), 0.004, 0.003, 0.0, 2000, 1e-6);
  s.particles.v[0] = Vec3(0.3, -0.1, 0.2);
  s.initialize();
  const double m = s.particles.mass[0];
  const Vec3 p0 = m * s.particles.v[0];
  const double vol = std::pow(0.004, 3);
  split_particles(s, {{0, Vec3(0, 0, 1)}});
  ASSERT_EQ(s.particles.size(), 3u);
  const std::size_t j = 2;
  EXPECT_DOUBLE_EQ(s.particles.mass[0] + s.particles.mass[j], m);
  EXPECT_NEAR(std::pow(s.particles.radius[0], 3) + std::pow(s.particles.radius[j], 3), vol, 1e-12 * vol);
  EXPECT_NEAR((s.particles.mass[0] * s.particles.v[0] + s.particles.mass[j] * s.particles.v[j] - p0).norm(), 0,
              1e-15);
  // Inside the parent: internally tangent to it, 0.2063 a from its centre.
  const double d0 = (s.particles.x[0] - s.particles.x[j]).norm();
  EXPECT_NEAR(d0, 2 * 0.004 * (1 - std::cbrt(0.5)), 1e-12);
  for (int k = 0; k < 2000; ++k) s.advance();
  // No force between them: they move together as the parent did.
  EXPECT_NEAR((s.particles.x[0] - s.particles.x[j]).norm(), d0, 1e-12);
  EXPECT_NEAR((s.particles.v[0] - s.particles.v[j]).norm(), 0, 1e-9);
}

TEST(Crushing, WeibullStrengthsHaveTheirMedianAndSizeEffect) {
  CrushingParams p;
  p.strength = 1e6;
  p.weibull_modulus = 3;
  p.reference_radius = 0.004;
  for (double a : {0.002, 0.004, 0.008}) {
    std::vector<double> s;
    for (std::size_t i = 0; i < 4000; ++i) s.push_back(particle_strength(p, i, a));
    std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
    const double median = 1e6 * std::pow(a / 0.004, -1.0) * std::cbrt(std::log(2.0));
    EXPECT_NEAR(s[s.size() / 2] / median, 1.0, 0.05) << a;
  }
  EXPECT_EQ(particle_strength(p, 7, 0.004), particle_strength(p, 7, 0.004));
  EXPECT_NE(particle_strength(p, 7, 0.004), particle_strength(p, 7, 0.004 * std::cbrt(0.5)));
}

// A swelling-2 sample compacted by the top wall with and without crushing.
nlohmann::json compaction(const std::string& tag, const std::vector<std::string>& crushing) {
  std::vector<std::string> sets = {
      "sample.generate.count=125", "boundary.walls.box=[0.055,0.055,0.055]",
      "stages=[{name: swelling, duration: 8, growth: {rate: 0.1, relaxed_pressure: 0.06}, "
      "species: {particle: {sliding: {mu: 0.2}}}}, "
      "{name: compaction, duration: 3, walls: {top: {velocity: 0.0033}}, analysis: compaction}]"};
  sets.insert(sets.end(), crushing.begin(), crushing.end());
  Deck deck = load_deck(std::string(FE2DEM_SOURCE_DIR) + "/inputs/diagnose/compaction_model.yaml", sets);
  RunOptions opt;
  opt.analyses = thesis_analyses();
  opt.out = std::filesystem::temp_directory_path() / ("fe2dem_crushing_" + tag + std::to_string(::getpid()));
  nlohmann::json s = run_dem(deck, opt);
  double mass = 0;
  for (double m : deck.system.particles.mass) mass += m;
  s["total_mass"] = mass;
  s["max_speed"] = 0.0;
  for (const Vec3& v : deck.system.particles.v) s["max_speed"] = std::max(s["max_speed"].get<double>(), v.norm());
  std::filesystem::remove_all(opt.out);
  return s;
}

TEST(Crushing, InACompactedPackingItLowersTheStressAndConservesMass) {
  const nlohmann::json intact = compaction("intact", {});
  const nlohmann::json crushed =
      compaction("crushed", {"stages[1].crushing={strength: 150, reference_radius: 0.004, min_radius: 0.003}"});
  EXPECT_EQ(intact["n_particles"].get<int>(), 125);
  EXPECT_GT(crushed["n_particles"].get<int>(), 125);
  EXPECT_NEAR(crushed["total_mass"].get<double>(), intact["total_mass"].get<double>(),
              1e-12 * intact["total_mass"].get<double>());
  EXPECT_LT(crushed["stress_top_max_Pa"].get<double>(), 0.95 * intact["stress_top_max_Pa"].get<double>());
  // No explosion from the fragments' overlap (which would reach ~1e3 m/s in a few steps):
  // speeds stay of the order of the top wall's, 1.04 m/s.
  EXPECT_LT(crushed["max_speed"].get<double>(), 10.0);
  std::cout << "particles " << crushed["n_particles"] << ", top stress " << crushed["stress_top_max_Pa"] << " vs "
            << intact["stress_top_max_Pa"] << ", max speed " << crushed["max_speed"] << " vs " << intact["max_speed"]
            << std::endl;
}

}  // namespace
}  // namespace fe2dem
