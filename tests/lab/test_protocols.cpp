// Stage analyses on synthetic records with known answers, the half-box volume split, and
// the sweep file reader.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "base/error.h"
#include "base/output.h"
#include "lab/protocols.h"
#include "tests/lab/camclay_measurements.h"
#include "lab/sweep.h"
#include "micro/measurements.h"

namespace fe2dem {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / "fe2dem_protocols";
  fs::create_directories(d);
  return d / name;
}

std::vector<std::vector<double>> read_csv(const fs::path& p) {
  std::ifstream f(p);
  std::string line;
  std::getline(f, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(f, line)) {
    std::vector<double> r;
    for (const std::string& c : split_csv_line(line)) r.push_back(c == "nan" ? NAN : std::stod(c));
    rows.push_back(r);
  }
  return rows;
}

TEST(HalfBox, SphereVolumeBelowAPlane) {
  const double a = 0.3, v = 4.0 / 3.0 * std::numbers::pi * a * a * a;
  EXPECT_DOUBLE_EQ(sphere_volume_below(1.0, a, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(sphere_volume_below(1.0, a, 1.5), v);
  EXPECT_NEAR(sphere_volume_below(1.0, a, 1.0), 0.5 * v, 1e-15);
  // A cap of height a/2: pi h^2 (3a - h)/3.
  EXPECT_NEAR(sphere_volume_below(1.0, a, 1.0 - a / 2), std::numbers::pi * 0.0225 * (0.9 - 0.15) / 3, 1e-15);
}

// Hydrostatic loading p = p0 + H eps_pl with elastic strain (p - p0)/K, then unloading
// at K: the analysis returns K and the hardening line, and eps_vol_pl starts at 0 with
// p_c = p0 and increases strictly.
TEST(Protocols, HydrostaticRecoversBulkModulusAndHardening) {
  const double p0 = 6e3, K = 5e7, H = 2e7;
  StageRecord r({"stage_volumetric_strain", "mean_wall_stress_Pa"});
  const double epl_max = 0.2;
  for (int i = 0; i <= 200; ++i) {  // loading
    const double epl = epl_max * i / 200.0, p = p0 + H * epl;
    r.add({epl + (p - p0) / K, p});
  }
  const double p_max = p0 + H * epl_max, e_max = epl_max + (p_max - p0) / K;
  for (int i = 1; i <= 100; ++i) {  // elastic unloading down to p0
    const double p = p_max - (p_max - p0) * i / 100.0;
    r.add({e_max - (p_max - p) / K, p});
  }
  const nlohmann::json j = analyse_hydrostatic(r, 11, scratch("hydro.csv"), scratch("hardening.csv"));
  EXPECT_NEAR(j["bulk_modulus_unloading_Pa"].get<double>(), K, 1e-6 * K);
  EXPECT_NEAR(j["plastic_volumetric_strain_max"].get<double>(), epl_max, 1e-9);
  const auto t = read_csv(scratch("hardening.csv"));
  ASSERT_EQ(t.size(), 11u);
  EXPECT_DOUBLE_EQ(t[0][1], 0.0);
  EXPECT_NEAR(t[0][2], p0, 1e-6);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(t[k][1], epl_max * k / 10.0, 1e-12);
    EXPECT_NEAR(t[k][2], p0 + H * t[k][1], 1e-6 * p_max) << k;
    if (k) EXPECT_GT(t[k][1], t[k - 1][1]);
  }
}

// The hydrostatic analysis given a Cam Clay "measurement": one porous-elastic Cam Clay
// point (kappa = 0.02, e0 = 0.8, p_t = 2 kPa, Table 7's hardening) loaded isotropically to
// a log compaction of 0.25 and unloaded to 1 % of the peak pressure, recorded as the DEM
// test's walls record it (engineering strain 1 - J, Cauchy pressure, volume fraction). The
// analysis must return the model's kappa, p_t and e0, and a porous hardening table on the
// model's p_c(eps_pl).
TEST(Protocols, HydrostaticCalibrationRecoversAPorousCamClay) {
  const auto c = test::porous_cam_clay(0.02, 0.6);
  const StageRecord r = test::camclay_hydrostatic(c, 0.25);
  const double kh = 0.02 / 1.8;
  HenckyCamClay at_peak(c);  // the model's own plastic strain at the peak
  at_peak.trial(std::exp(-0.25 / 3) * Mat3::Identity(), 1);
  at_peak.commit();
  const double e_pl = at_peak.plastic_volumetric_strain();
  const nlohmann::json j = analyse_hydrostatic(r, 11, scratch("hydro_cc.csv"), scratch("hardening_cc.csv"),
                                               scratch("hardening_porous_cc.csv"));
  const nlohmann::json& pe = j["porous_elasticity"];
  EXPECT_NEAR(pe["kappa_hat"].get<double>(), kh, 1e-6 * kh);
  EXPECT_NEAR(pe["kappa"].get<double>(), 0.02, 1e-6 * 0.02);
  EXPECT_NEAR(pe["e0"].get<double>(), 0.8, 1e-12);
  EXPECT_NEAR(pe["tensile_limit_Pa"].get<double>(), 2e3, 1e-3 * 2e3);
  EXPECT_FALSE(pe["tensile_limit_at_search_bound"].get<bool>());
  const auto t = read_csv(scratch("hardening_porous_cc.csv"));
  ASSERT_EQ(t.size(), 11u);
  EXPECT_NEAR(t.back()[1], e_pl, 1e-9);
  // The first point is the elastic limit p_c(0), found to within a row (0.0005 of strain).
  EXPECT_NEAR(t[0][2], 5084, (5084 + 2e3) / kh * 0.0005);
  for (std::size_t k = 1; k < t.size(); ++k)
    EXPECT_NEAR(t[k][2], c->hardening.p_c(t[k][1]), 2e-3 * c->hardening.p_c(t[k][1])) << "point " << k + 1;
  // The linear-elastic correction (the secant from the peak to half of it) counts most of
  // the elastic strain, recovered at low pressure, as plastic: 0.209 against 1 - J_pl = 0.151.
  EXPECT_GT(j["plastic_volumetric_strain_max"].get<double>() - (1 - std::exp(-e_pl)), 0.05);
}

// A Cam Clay whose porous law is tied to the yield pressure (p_t = 0.5 p_c, kappa = 0.02 at
// 1 MPa, the modulus at the peak as p_c^0.4), with the same two cycles: the tied fit returns
// chi, m and kappa_hat at the highest peak, and its hardening table is the model's; the
// untied law through the three branches misfits them.
TEST(Protocols, HydrostaticCyclesReturnAnElasticityTiedToTheYieldPressure) {
  auto c = test::porous_cam_clay(0.02, 0.6);
  c->porous->tensile_limit = 0;
  c->porous->tensile_limit_ratio = 0.5;
  c->porous->modulus_exponent = 0.4;
  c->porous->reference_pressure = 1e6;
  c->validate("test");
  const nlohmann::json j = analyse_hydrostatic(test::camclay_hydrostatic(c, 0.25, {0.10, 0.18}), 11,
                                               scratch("hydro_tied.csv"), scratch("hardening_tied.csv"),
                                               scratch("hardening_porous_tied_cc.csv"));
  const nlohmann::json& pe = j["porous_elasticity"];
  ASSERT_EQ(pe["branches"].size(), 3u);
  ASSERT_TRUE(pe.contains("tied")) << pe;
  const nlohmann::json& t = pe["tied"];
  const double p_ref = t["reference_pressure_Pa"].get<double>();
  EXPECT_NEAR(p_ref, pe["branches"][2]["peak_Pa"].get<double>(), 1e-9 * p_ref);
  const double kh = 0.02 / 1.8 * std::pow(p_ref / 1e6, 0.6);
  EXPECT_NEAR(t["kappa_hat"].get<double>(), kh, 1e-4 * kh);
  EXPECT_NEAR(t["kappa"].get<double>(), kh * 1.8, 1e-4 * kh * 1.8);
  EXPECT_NEAR(t["tensile_limit_ratio"].get<double>(), 0.5, 1e-3);
  EXPECT_NEAR(t["modulus_exponent"].get<double>(), 0.4, 1e-3);
  EXPECT_FALSE(t["tensile_limit_ratio_at_search_bound"].get<bool>());
  EXPECT_FALSE(t["modulus_exponent_at_search_bound"].get<bool>());
  EXPECT_LT(t["rms_ln_volume"].get<double>(), 1e-6);
  EXPECT_GT(pe["rms_ln_volume"].get<double>(), 100 * t["rms_ln_volume"].get<double>());
  for (const auto& b : pe["branches"]) {
    EXPECT_LT(b["rms_ln_volume_of_the_tied_law"].get<double>(), 1e-6) << b;
    EXPECT_LT(b["rms_ln_volume"].get<double>(), 1e-6) << b;  // each branch is a porous law of its own
  }
  EXPECT_GT(pe["branches"][0]["rms_ln_volume_of_the_joint_law"].get<double>(), 1e-4);
  const auto h = read_csv(scratch("hardening_porous_tied_cc_tied.csv"));
  ASSERT_EQ(h.size(), 11u);
  for (std::size_t k = 1; k < h.size(); ++k)
    EXPECT_NEAR(h[k][2], c->hardening.p_c(h[k][1]), 2e-3 * c->hardening.p_c(h[k][1])) << "point " << k + 1;
}

// The same with two load-unload cycles on the way (at log compactions 0.10 and 0.18, each
// down to 10 % of its pressure): three unloading branches, each fitted alone and all at once
// give the model's kappa_hat and p_t, and the hardening table is the one without cycles.
TEST(Protocols, HydrostaticCyclesGiveOnePorousLawThroughEveryUnloading) {
  const auto c = test::porous_cam_clay(0.02, 0.6);
  const double kh = 0.02 / 1.8;
  const nlohmann::json plain = analyse_hydrostatic(test::camclay_hydrostatic(c, 0.25), 11, scratch("hydro_p.csv"),
                                                   scratch("hardening_p.csv"), scratch("hardening_porous_p.csv"));
  const nlohmann::json j = analyse_hydrostatic(test::camclay_hydrostatic(c, 0.25, {0.10, 0.18}), 11,
                                               scratch("hydro_cy.csv"), scratch("hardening_cy.csv"),
                                               scratch("hardening_porous_cy.csv"));
  const nlohmann::json& pe = j["porous_elasticity"];
  ASSERT_EQ(pe["branches"].size(), 3u);
  EXPECT_EQ(plain["porous_elasticity"]["branches"].size(), 1u);
  for (const auto& b : pe["branches"]) {
    EXPECT_NEAR(b["kappa_hat"].get<double>(), kh, 1e-6 * kh) << b;
    EXPECT_NEAR(b["tensile_limit_Pa"].get<double>(), 2e3, 2e-3 * 2e3) << b;
  }
  EXPECT_NEAR(pe["kappa_hat"].get<double>(), kh, 1e-6 * kh);
  EXPECT_NEAR(pe["tensile_limit_Pa"].get<double>(), 2e3, 1e-3 * 2e3);
  EXPECT_EQ(pe["unloading_rows"].get<std::size_t>(),
            pe["branches"][0]["rows"].get<std::size_t>() + pe["branches"][1]["rows"].get<std::size_t>() +
                pe["branches"][2]["rows"].get<std::size_t>());
  // The branches' peaks: the normal consolidation line's pressure at 0.10 and 0.18, then the top.
  EXPECT_LT(pe["branches"][0]["peak_Pa"].get<double>(), pe["branches"][1]["peak_Pa"].get<double>());
  const auto a = read_csv(scratch("hardening_porous_p.csv")), b = read_csv(scratch("hardening_porous_cy.csv"));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(b[k][1], a[k][1], 1e-9) << "point " << k + 1;
    EXPECT_NEAR(b[k][2], a[k][2], 2e-3 * a[k][2]) << "point " << k + 1;
  }
}

// Compaction: loading to eps 0.2 with sigma = A eps^2, unloading at slope S until the top
// stress vanishes at eps_max - sigma_max/S: the residual strain and the recovery follow.
TEST(Protocols, CompactionPeakResidualAndRecovery) {
  const std::vector<std::string> cols = {"stage_volumetric_strain", "wall_stress_z_min_Pa",
                                         "wall_stress_z_max_Pa", "com_z_m", "wall_position_z_min_m",
                                         "wall_position_z_max_m", "volume_fraction_bottom_half",
                                         "volume_fraction_top_half", "elastic_energy_J"};
  StageRecord r(cols);
  const double A = 1e8, S = 4e8, L = 0.1;
  const auto add = [&](double e, double s) {
    const double h = L * (1 - e);
    r.add({e, 0.9 * s, s, 0.5 * h + 0.01 * e, 0.0, h, 0.5 / (1 - e), 0.5 / (1 - e), 0.0});
  };
  for (int i = 0; i <= 100; ++i) add(0.2 * i / 100.0, A * std::pow(0.2 * i / 100.0, 2));
  const double smax = A * 0.04, eres = 0.2 - smax / S;
  for (int i = 1; i <= 100; ++i) {
    const double e = 0.2 - 0.2 * i / 100.0;
    add(e, std::max(0.0, smax - S * (0.2 - e)));
  }
  const nlohmann::json j = analyse_compaction(r, scratch("compaction.csv"));
  EXPECT_DOUBLE_EQ(j["volumetric_strain_max"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(j["stress_top_max_Pa"].get<double>(), smax);
  EXPECT_NEAR(j["stress_bottom_max_Pa"].get<double>(), 0.9 * smax, 1e-6);
  EXPECT_NEAR(j["volumetric_strain_residual"].get<double>(), eres, 0.2 / 100 + 1e-12);
  EXPECT_NEAR(j["elastic_recovery"].get<double>(), smax / S, 0.2 / 100 + 1e-12);
  EXPECT_TRUE(j["top_wall_separated"].get<bool>());
  // On the bottom stress 0.9 A eps^2: secant below 0.1 = 0.9 A 0.1, above 0.9 A 0.3.
  EXPECT_NEAR(j["soft_region_secant_modulus_Pa"].get<double>(), 0.9 * A * 0.1, 1e-6 * A);
  EXPECT_NEAR(j["stiff_region_secant_modulus_Pa"].get<double>(), 0.9 * A * 0.3, 1e-6 * A);
  // The centre of mass sits 0.01 eps above the homogeneous one.
  EXPECT_NEAR(j["com_z_excess_at_max_m"].get<double>(), 0.002, 1e-12);
}

// Triaxial: sigma_3 held, sigma_1 rising to a plateau q = M p: M comes out.
TEST(Protocols, TriaxialCriticalStateRatio) {
  StageRecord r({"stage_axial_strain", "stage_volumetric_strain", "wall_stress_z_min_Pa",
                 "wall_stress_z_max_Pa", "wall_stress_x_min_Pa", "wall_stress_x_max_Pa",
                 "wall_stress_y_min_Pa", "wall_stress_y_max_Pa", "stress_xx_Pa", "stress_yy_Pa",
                 "stress_zz_Pa"});
  const double s3 = 6e4, M = 0.6;
  const double s1_cs = s3 * (3 + 2 * M) / (3 - M);  // q = M p with sigma_3 fixed
  for (int i = 0; i <= 100; ++i) {
    const double ea = 0.2 * i / 100.0;
    const double s1 = s3 + (s1_cs - s3) * (1 - std::exp(-ea / 0.02));
    r.add({ea, 0.1 * ea, s1, s1, s3, s3, s3, s3, -s3, -s3, -s1});
  }
  const nlohmann::json j = analyse_triaxial(r, scratch("triaxial.csv"));
  EXPECT_NEAR(j["M_critical_state"].get<double>(), M, 1e-3);
  EXPECT_NEAR(j["M_critical_state_love_weber"].get<double>(), M, 1e-3);
  EXPECT_NEAR(j["sigma_3_critical_state_Pa"].get<double>(), s3, 1e-9);
  EXPECT_NEAR(j["p_critical_state_Pa"].get<double>(), (s1_cs + 2 * s3) / 3, 1e-3 * s3);
}

TEST(Protocols, TooFewRecordsIsAClearError) {
  StageRecord r({"stage_volumetric_strain", "mean_wall_stress_Pa"});
  r.add({0, 1});
  EXPECT_THROW(analyse_hydrostatic(r, 11, scratch("a.csv"), scratch("b.csv")), Error);
}

TEST(Sweep, GridProductNamesAndLinkedKeys) {
  const fs::path deck = scratch("deck.yaml");
  std::ofstream(deck) << "# a deck\n";
  const fs::path file = scratch("sweep.yaml");
  std::ofstream(file) << R"(
deck: deck.yaml
set: {run.record_every: 50}
grid:
  species.particle.normal.k1: [10, 20]
  stages[1].duration,stages[1].walls.top.sinusoid.period: [1, 10, 100]
labels: {"stages[1].duration,stages[1].walls.top.sinusoid.period": T}
collect: {p: final.pressure_Pa}
)";
  const SweepSpec s = read_sweep(file.string(), {"sample.generate.count=27"});
  ASSERT_EQ(s.cases.size(), 6u);
  EXPECT_EQ(s.cases[0].name, "k1=10_T=1");
  EXPECT_EQ(s.cases[5].name, "k1=20_T=100");
  const std::vector<std::string> want = {"run.record_every=50", "species.particle.normal.k1=20",
                                         "stages[1].duration=100", "stages[1].walls.top.sinusoid.period=100",
                                         "sample.generate.count=27"};
  EXPECT_EQ(s.cases[5].overrides, want);
  EXPECT_EQ(s.cases[5].parameters["T"].get<int>(), 100);
  EXPECT_EQ(s.collect.size(), 1u);
  std::ofstream(file) << "deck: deck.yaml\ngrids: {}\n";
  EXPECT_THROW(read_sweep(file.string()), Error);
  std::ofstream(file) << "deck: missing.yaml\n";
  EXPECT_THROW(read_sweep(file.string()), Error);
}

TEST(Sweep, SummaryPaths) {
  const nlohmann::json s = {{"final", {{"p", 3.0}}},
                            {"stages", {{{"name", "prep"}, {"nu", 0.4}}, {{"name", "test"}, {"nu", 0.5}}}}};
  EXPECT_EQ(summary_value(s, "final.p").get<double>(), 3.0);
  EXPECT_EQ(summary_value(s, "stages[0].nu").get<double>(), 0.4);
  EXPECT_EQ(summary_value(s, "stages[-1].nu").get<double>(), 0.5);
  EXPECT_EQ(summary_value(s, "stages[test].nu").get<double>(), 0.5);
  EXPECT_TRUE(summary_value(s, "stages[5].nu").is_null());
  EXPECT_TRUE(summary_value(s, "final.q").is_null());
}

}  // namespace
}  // namespace fe2dem
