// The diagnosis finds an effect hidden in data. Each test makes "measured" data with the
// forward model, one hidden mechanism and 2 % noise (fe2dem synthesize; the diagnosis
// reads only the dataset file and its CSVs, never the generator's settings), then
// requires the right cause, its key parameter within a stated tolerance and a held-out
// gain of at least 30 %; a control without a mechanism must give "no significant
// discrepancy", and a design that confounds strain rate with temperature must be
// reported as not separable, with the test that would separate the two. The hidden
// values and noise seeds differ from the generator files' own (set here), so the
// diagnosis is not tuned to one dataset.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "diagnose/diagnose.h"
#include "diagnose/synthesize.h"

namespace fe2dem {
namespace {

namespace fs = std::filesystem;

struct Result {
  nlohmann::json summary;
  std::string report;
};

Result diagnose_hidden(const std::string& generator, const std::vector<std::string>& sets) {
  const fs::path dir = fs::temp_directory_path() / ("fe2dem_diagnose_" + std::to_string(::getpid()) + "_" +
                                                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(dir);
  const std::string gen = std::string(FE2DEM_SOURCE_DIR) + "/inputs/diagnose/" + generator;
  synthesize_dataset(gen, dir / "data", sets, nullptr);
  DiagnoseOptions opt;
  opt.out = dir / "diagnosis";
  Result r;
  r.summary = run_diagnosis((dir / "data" / "dataset.yaml").string(), opt);
  std::ifstream f(opt.out / "report.md");
  r.report.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  fs::remove_all(dir);
  return r;
}

double cause_value(const Result& r, const std::string& name) {
  return r.summary["cause_parameters"][name]["value"].get<double>();
}

void expect_named(const Result& r, const std::string& cause) {
  EXPECT_EQ(r.summary["cause"], cause) << r.summary.dump(1);
  EXPECT_GE(r.summary["heldout_gain"].get<double>(), 0.30);
  EXPECT_LT(r.summary["extended_rmse"].get<double>(), r.summary["baseline_rmse"].get<double>());
  EXPECT_NE(r.report.find("**Cause: " + cause + "**"), std::string::npos);
}

TEST(Diagnose, HiddenWallFrictionIsNamedAndItsCoefficientRecovered) {
  const Result r = diagnose_hidden("generate_wall_friction.yaml",
                                   {"truth.mechanism.mu_wall=0.25", "noise.seed=11"});
  expect_named(r, "wall_friction");
  EXPECT_NEAR(cause_value(r, "mu_wall"), 0.25, 0.25 * 0.25);  // within 25 %
  EXPECT_TRUE(r.summary["separable"].get<bool>());
}

TEST(Diagnose, HiddenRateDependentMasticIsNamedAndItsRelaxationTimeRecovered) {
  const Result r = diagnose_hidden("generate_rate.yaml", {"truth.mechanism.tau=3.0", "noise.seed=12"});
  expect_named(r, "rate_mastic");
  EXPECT_LT(std::abs(std::log(cause_value(r, "tau") / 3.0)), std::log(2.0));  // within a factor 2
}

TEST(Diagnose, HiddenTemperatureShiftIsNamedAndItsActivationEnergyRecovered) {
  const Result r = diagnose_hidden("generate_temperature.yaml",
                                   {"truth.mechanism.activation_energy=1.0e5", "noise.seed=13"});
  expect_named(r, "temperature_shift");
  EXPECT_NEAR(cause_value(r, "activation_energy"), 1.0e5, 0.35e5);  // within 35 %
}

TEST(Diagnose, UnloadingStiffnessIsABaselineParameterAndNoMechanismStandsInForIt) {
  // Data that unload make k2*/k1 a baseline constant: recovered there, and no mechanism
  // is named for an unloading stiffness other than the model deck's.
  const Result r = diagnose_hidden("generate_unloading.yaml", {"truth.k2_over_k1=12", "noise.seed=14"});
  EXPECT_EQ(r.summary["cause"], "no significant discrepancy") << r.summary.dump(1);
  const nlohmann::json& k = r.summary["baseline"]["parameters"]["k2_over_k1"];
  EXPECT_NEAR(k["value"].get<double>(), 12.0, 0.3 * 12.0) << k;  // within 30 %
  EXPECT_TRUE(k["at_bound"].is_null()) << k;
}

TEST(Diagnose, HiddenCrushingIsNamedAndItsStrengthRecovered) {
  // At 1.5e7 (and below) stones break in bursts at 39-46 particles a test, the curve
  // jumps by tens of percent from one burst to the next, and the response at the truth
  // differs from a neighbouring point's by more than a mechanism's gain: no size this small
  // resolves it (docs/diagnose.md).
  const Result r = diagnose_hidden("generate_crushing.yaml", {"truth.mechanism.strength=2.5e7", "noise.seed=15"});
  expect_named(r, "crushing");
  EXPECT_LT(std::abs(std::log(cause_value(r, "strength") / 2.5e7)), std::log(1.5));  // within a factor 1.5
}

TEST(Diagnose, DataFromAGeneratorOfAnotherFormGiveNoFalseCauseAndTheSizeRuleSpeaks) {
  // Another deck (damping, swelling, tangential spring), size, packing seed and a haversine
  // press: at 39-78 particles a test the model's own packing scatter (about 40 % between
  // packings) is far above the effect, so the diagnosis may name the hidden wall friction
  // or nothing, never another cause, and it must say that its size is too small.
  const Result r = diagnose_hidden("generate_wall_friction_other_form.yaml",
                                   {"truth.mechanism.mu_wall=0.25", "noise.seed=18"});
  const std::string cause = r.summary["cause"];
  EXPECT_TRUE(cause == "wall_friction" || cause == "no significant discrepancy") << r.summary.dump(1);
  const nlohmann::json& noise = r.summary["model_noise"];
  ASSERT_TRUE(noise.is_object()) << r.summary.dump(1);
  EXPECT_EQ(noise["packing_seeds"].size(), 5u);
  EXPECT_FALSE(noise["size_ok"].get<bool>()) << noise;
  EXPECT_GT(noise["recommended_particles_per_box"].get<int>(), 4 * 64) << noise;
  for (const auto& [test, state] : r.summary["model"]["initial_state"].items())
    EXPECT_EQ(state["press"], "time column") << test;
  EXPECT_NE(r.report.find("Too few particles per box"), std::string::npos);
  // A named cause is refitted on every packing; its error holds that spread too.
  if (cause == "wall_friction") {
    const nlohmann::json& mu = r.summary["cause_parameters"]["mu_wall"];
    ASSERT_EQ(mu["packing_values"].size(), 5u) << mu;
    EXPECT_GE(mu["std_error"].get<double>(), mu["gauss_newton_std_error"].get<double>()) << mu;
  }
}

TEST(Diagnose, AWeakRateEffectInDataOfAnotherFormIsNoFalsePositive) {
  // The same generator of another form, two press speeds 4x apart and a mastic whose
  // relaxation time makes the fast test about 6 % stiffer than the slow one: far below the
  // packing scatter at this size, so the diagnosis reports nothing significant, or rate
  // with a held-out gain below 10 %; never another cause.
  const Result r = diagnose_hidden("generate_weak_rate_other_form.yaml",
                                   {"truth.mechanism.tau=0.12", "noise.seed=34", "generator.seed=9"});
  const std::string cause = r.summary["cause"];
  if (cause == "rate_mastic") {
    EXPECT_LT(r.summary["heldout_gain"].get<double>(), 0.10) << r.summary.dump(1);
  } else {
    EXPECT_EQ(cause, "no significant discrepancy") << r.summary.dump(1);
  }
  EXPECT_FALSE(r.summary["model_noise"]["size_ok"].get<bool>()) << r.summary["model_noise"];
}

TEST(Diagnose, ControlWithoutMechanismGivesNoSignificantDiscrepancy) {
  const Result r = diagnose_hidden("generate_rate.yaml", {"truth={k1: 22, mu: 0.12, scale: 2.0}", "noise.seed=16"});
  EXPECT_EQ(r.summary["cause"], "no significant discrepancy") << r.summary.dump(1);
  EXPECT_EQ(r.summary["heldout_gain"].get<double>(), 0.0);
  EXPECT_NE(r.report.find("No significant discrepancy"), std::string::npos);
}

TEST(Diagnose, ConfoundedDesignIsReportedAsNotSeparableWithTheTestThatWould) {
  // Strain rate and temperature rise together across the tests; a rate-dependent mastic
  // without temperature dependence is hidden.
  const Result r = diagnose_hidden("generate_confounded.yaml", {"truth.mechanism.tau=2.5", "noise.seed=17"});
  const std::string cause = r.summary["cause"];
  EXPECT_TRUE(cause == "rate_mastic" || cause == "temperature_shift") << r.summary.dump(1);
  EXPECT_FALSE(r.summary["separable"].get<bool>()) << r.summary.dump(1);
  const std::string s = r.summary["separating_test"];
  EXPECT_NE(s.find("another temperature with the same height and press speed"), std::string::npos) << s;
  EXPECT_NE(r.summary["residual_structure"]["collinear"].dump().find("strain rate and temperature"), std::string::npos)
      << r.summary["residual_structure"].dump(1);
  EXPECT_NE(r.report.find("cannot separate"), std::string::npos);
}

}  // namespace
}  // namespace fe2dem
