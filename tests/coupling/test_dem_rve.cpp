// SPDX-License-Identifier: MIT
// The DEM RVE as a material point: trial/commit semantics, state packing, the condensed
// tangent against finite differences of the RVE, Hill-Mandel, the roller's unstressed
// sample.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "coupling/dem_rve.h"
#include "base/error.h"
#include "tests/coupling/rve_helpers.h"

namespace fe2dem {
namespace {

double rel_err(const Mat9& a, const Mat9& ref) { return (a - ref).norm() / ref.norm(); }

Mat3 diag(double x, double y, double z) { return Vec3(x, y, z).asDiagonal(); }

/// The small sample with friction raised to mu = 1 (its contacts stick), compacted
/// isotropically by 3 % so that it is well jammed (Z ~ 5, few rattlers), relaxed.
DemRve stick_rve(std::shared_ptr<DemRveSettings> st) {
  System sys = test::small_sample();
  sys.particle_law.sliding.mu_static = sys.particle_law.sliding.mu_dynamic = 1.0;
  DemRve rve(sys, st);
  rve.trial(0.97 * Mat3::Identity(), 1);
  rve.commit();
  // A slight unloading puts every contact on its elastic (k2) branch with a margin, so
  // that perturbations of either sign stay on it.
  rve.trial(0.97 * (1 + 2e-4) * Mat3::Identity(), 1);
  rve.commit();
  return rve;
}

TEST(DemRve, CondensedTangentMatchesFiniteDifferencesInAStickState) {
  auto st = std::make_shared<DemRveSettings>();
  st->hold.tolerance = 1e-6;
  st->hold.max_steps = 200000;
  st->fd_step = 1e-6;
  DemRve rve = stick_rve(st);
  // The tangent of the relaxed state: a trial at the committed F (the hold only).
  rve.trial(rve.committed_F(), 1);
  int touching = 0, sliding = 0;
  for (const ParticlePair& p : rve.trial_system().pairs())
    if (p.touching) ++touching, sliding += p.history.sliding.sliding;
  ASSERT_GT(touching, 200);
  EXPECT_EQ(sliding, 0) << "not a stick state";
  const Mat9 fd = rve.tangent(DemRveSettings::Tangent::FiniteDifference);
  const Mat9 condensed = rve.tangent(DemRveSettings::Tangent::Condensed);
  const Mat9 affine = rve.tangent(DemRveSettings::Tangent::Affine);
  const NetworkTangent net = rve.network(false);
  std::cout << "[ stick state ] " << net.contacts << " contacts, " << net.rattlers
            << " rattlers; |condensed - fd| / |fd| = " << rel_err(condensed, fd)
            << ", |affine - fd| / |fd| = " << rel_err(affine, fd) << "\n";
  EXPECT_LT(rel_err(condensed, fd), 0.02);
  // The affine (Voigt) estimate ignores the fluctuations: far stiffer.
  EXPECT_GT(rel_err(affine, fd), 0.5);
  // The spatial tangent's shear moduli are positive, the bulk part well above them.
  const auto C = voigt6(spatial_tangent(rve.trial_system().stress() * rve.trial_F().determinant() *
                                            rve.trial_F().inverse().transpose(),
                                        condensed, rve.trial_F()));
  for (int i = 3; i < 6; ++i) EXPECT_GT(C(i, i), 0);
  EXPECT_GT(C(0, 0), C(3, 3));
}

TEST(DemRve, TrialLeavesTheCommittedStateAndIsDeterministic) {
  auto st = std::make_shared<DemRveSettings>();
  DemRve rve(test::small_sample(), st);
  std::vector<double> before, after;
  rve.pack(before);
  const Mat3 F = diag(1, 1, 0.995);
  const MaterialResponse a = rve.trial(F, 1);
  EXPECT_TRUE(a.tangent_deferred);
  const Mat9 Da = rve.deferred_tangent();
  const MaterialResponse b = rve.trial(diag(1.001, 1, 0.99), 1);
  const Mat9 Db = rve.deferred_tangent();
  const MaterialResponse c = rve.trial(F, 1);
  rve.pack(after);
  EXPECT_EQ(before, after);
  EXPECT_EQ(a.P, c.P);  // bit for bit
  EXPECT_EQ(Da, rve.deferred_tangent());
  EXPECT_NE(Da, Db);
  EXPECT_NE(a.P, b.P);
  // Compression raises the axial stress above the lateral ones.
  EXPECT_LT(a.P(2, 2), a.P(0, 0));
  rve.commit();
  EXPECT_EQ(rve.committed_F(), F);
}

TEST(DemRve, PackedStateContinuesIdentically) {
  auto st = std::make_shared<DemRveSettings>();
  DemRve rve(test::small_sample(), st);
  rve.trial(diag(1, 1, 0.995), 1);
  rve.commit();
  std::vector<double> packed;
  rve.pack(packed);
  DemRve copy(test::small_sample(), st);
  EXPECT_EQ(copy.unpack(packed.data(), packed.data() + packed.size()), packed.data() + packed.size());
  const Mat3 F = diag(1, 1, 0.99);
  EXPECT_EQ(rve.trial(F, 1).P, copy.trial(F, 1).P);
  EXPECT_THROW(copy.unpack(packed.data(), packed.data() + packed.size() / 2), Error);
}

// Adaptive evaluation: a small increment answers by the linearisation of the last DEM
// state (no DEM steps), commits F and keeps the packing; the next DEM trial deforms that
// packing from F_dem, so it gives bit for bit what an RVE that never skipped gives; the
// packed state carries the skip; a reversal or the skip cap runs the DEM.
TEST(DemRve, AdaptiveEvaluationLinearisesSmallIncrementsAndResumesFromTheDemState) {
  auto full = std::make_shared<DemRveSettings>();
  auto adaptive = std::make_shared<DemRveSettings>(*full);
  adaptive->adaptive_strain = 1e-4;
  adaptive->adaptive_max_skips = 2;
  DemRve a(test::small_sample(), adaptive), f(test::small_sample(), full);
  const Mat3 F1 = diag(1, 1, 0.998), F2 = diag(1, 1, 0.99797), F3 = diag(1, 1, 0.996);
  MaterialResponse r1 = a.trial(F1, 1);
  EXPECT_FALSE(r1.linearised);  // the first trial always runs the DEM
  EXPECT_EQ(r1.P, f.trial(F1, 1).P);
  r1.dPdF = a.deferred_tangent();
  a.commit();
  f.commit();
  const MaterialResponse r2 = a.trial(F2, 1);
  ASSERT_TRUE(r2.linearised);
  EXPECT_EQ(a.last_record().substeps + a.last_record().hold_steps, 0);
  // P = P_dem + A_dem : (F - F_dem), written out here independently of the RVE's loop.
  Eigen::Matrix<double, 9, 1> dF_rows;
  for (int i = 0; i < 3; ++i)
    for (int J = 0; J < 3; ++J) dF_rows(voigt9(i, J)) = (F2 - F1)(i, J);
  const Eigen::Matrix<double, 9, 1> P9 = r1.dPdF * dF_rows;
  for (int i = 0; i < 3; ++i)
    for (int J = 0; J < 3; ++J) EXPECT_NEAR(r2.P(i, J), r1.P(i, J) + P9(voigt9(i, J)), 1e-9 * r1.P.norm());
  EXPECT_EQ(r2.dPdF, r1.dPdF);
  a.commit();
  EXPECT_EQ(a.committed_F(), F2);
  EXPECT_EQ(a.dem_F(), F1);
  // The skipped state travels packed: a copy continues identically.
  std::vector<double> packed;
  a.pack(packed);
  DemRve copy(test::small_sample(), adaptive);
  copy.unpack(packed.data(), packed.data() + packed.size());
  // A large increment runs the DEM from the packing at F1, as the RVE that never skipped.
  const MaterialResponse r3 = a.trial(F3, 1);
  EXPECT_FALSE(r3.linearised);
  EXPECT_GT(a.last_record().substeps, 0);
  EXPECT_EQ(r3.P, f.trial(F3, 1).P);
  EXPECT_EQ(a.deferred_tangent(), f.deferred_tangent());
  EXPECT_EQ(copy.trial(F3, 1).P, r3.P);
  // Within a step, a point that ran the DEM keeps running it, even back near F_dem.
  EXPECT_FALSE(copy.trial(F2, 1).linearised);
  // Reversal: from F2 back towards F1 against the increment that led to F1 runs the DEM;
  // an increment along it within the threshold linearises, and within the step it keeps
  // linearising up to twice the threshold.
  DemRve fresh(test::small_sample(), adaptive);
  fresh.unpack(packed.data(), packed.data() + packed.size());
  EXPECT_FALSE(fresh.trial(diag(1, 1, 0.99799), 1).linearised);
  fresh.unpack(packed.data(), packed.data() + packed.size());
  EXPECT_TRUE(fresh.trial(diag(1, 1, 0.99792), 1).linearised);   // |F - F_dem| = 8e-5
  EXPECT_TRUE(fresh.trial(diag(1, 1, 0.99785), 1).linearised);   // 1.5e-4 < 2e-4
  EXPECT_FALSE(fresh.trial(diag(1, 1, 0.99775), 1).linearised);  // 2.5e-4
  EXPECT_FALSE(fresh.trial(diag(1, 1, 0.99792), 1).linearised);  // DEM until the commit
  // The skip cap: after two linearised commits the third trial runs the DEM.
  DemRve c(test::small_sample(), adaptive);
  c.trial(F1, 1);
  c.commit();
  for (double z : {0.99799, 0.99798}) {
    ASSERT_TRUE(c.trial(diag(1, 1, z), 1).linearised);
    c.commit();
  }
  EXPECT_FALSE(c.trial(diag(1, 1, 0.99797), 1).linearised);
}

// Hill-Mandel: the macro work sum P : dF V0 along an oedometric path against the work the
// particles deliver to their contacts (springs plus dissipation). The difference is the
// over-stress of the deforming packing above the relaxed one that P reports (and what
// background damping takes): it vanishes in the quasi-static limit of the inertial number.
double contact_over_macro_work(double inertial_number) {
  auto st = std::make_shared<DemRveSettings>();
  st->track_work = true;
  st->inertial_number = inertial_number;
  DemRve rve(test::small_sample(), st);
  Mat3 F_prev = Mat3::Identity();
  Mat3 P_prev = rve.committed_system().stress();  // F = I: P = sigma
  double macro = 0;
  for (int k = 1; k <= 10; ++k) {
    const Mat3 F = diag(1, 1, 1 - 2e-3 * k);
    const MaterialResponse r = rve.trial(F, 1);
    rve.commit();
    macro += 0.5 * ((P_prev + r.P).cwiseProduct(F - F_prev)).sum() * rve.reference_volume();
    F_prev = F;
    P_prev = r.P;
  }
  std::cout << "[ Hill-Mandel ] I = " << inertial_number << ": macro work " << macro
            << " J, contact work " << rve.committed_work() << " J\n";
  EXPECT_GT(macro, 0);
  return rve.committed_work() / macro;
}

TEST(DemRve, HillMandelMacroWorkEqualsContactWorkInTheQuasiStaticLimit) {
  const double fast = contact_over_macro_work(1e-3), slow = contact_over_macro_work(1e-4);
  EXPECT_NEAR(slow, 1.0, 0.04);
  EXPECT_LT(std::abs(slow - 1), 0.5 * std::abs(fast - 1));
}

const nlohmann::json& stage(const nlohmann::json& summary, const std::string& name) {
  for (const auto& s : summary.at("stages"))
    if (s.at("name") == name) return s;
  throw Error("no stage " + name);
}

/// The roller sample's RVE (its final.h5 in `dir`) reloaded oedometrically by 0.2 % twice:
/// the mean stresses (compression positive) and the number of trials whose hold reached its
/// step cap.
struct Reload {
  double rest, p1, p2;
  long unsettled;
};
Reload reload(const std::filesystem::path& dir) {
  RveSpec spec;
  spec.deck = std::string(FE2DEM_SOURCE_DIR) + "/inputs/rve/sample_roller.yaml";
  spec.sample = (dir / "final.h5").string();
  DemRve rve(prepare_rve_sample(spec, nullptr), std::make_shared<DemRveSettings>());
  const long before = DemRve::unsettled_trials();
  Reload r;
  r.rest = rve.trial(Mat3::Identity(), 1).P.norm();
  r.p1 = -rve.trial(diag(1, 1, 0.998), 1).P.trace() / 3;
  rve.commit();
  r.p2 = -rve.trial(diag(1, 1, 0.996), 1).P.trace() / 3;
  r.unsettled = DemRve::unsettled_trials() - before;
  return r;
}

// The FE2 roller's sample, precompacted to 6e5 Pa and unloaded: jammed (static, with more
// than 3 contacts per non-rattler) at no stress, a fixed cell holds it there, and reloaded
// it is a solid: every hold settles and the stress rises. Precompacted to 1e5 Pa it is
// jammed at rest too, but reloaded its holds run to their cap (the packing creeps).
TEST(DemRve, TheRollerSampleIsJammedWithoutStressAndReloadsQuasiStatically) {
  const auto dir = std::filesystem::temp_directory_path() / "fe2dem_roller_sample";
  const nlohmann::json summary = test::run_roller_sample(dir);
  const double p_pre = stage(summary, "settle").at("pressure_Pa");
  EXPECT_NEAR(p_pre, 6e5, 0.05 * 6e5);
  const nlohmann::json& held = stage(summary, "hold");
  EXPECT_TRUE(held.at("solid").at("solid").get<bool>());
  EXPECT_GT(held.at("coordination_nonrattler").get<double>(), 3.5);
  EXPECT_LT(std::abs(held.at("pressure_Pa").get<double>()), 1e-3 * p_pre);
  EXPECT_LT(held.at("deviatoric_stress_Pa").get<double>(), 1e-3 * p_pre);
  const Reload r = reload(dir);
  EXPECT_LT(r.rest, 1e-3 * p_pre);
  EXPECT_EQ(r.unsettled, 0);
  EXPECT_GT(r.p1, 0.05 * p_pre);
  EXPECT_GT(r.p2, 1.5 * r.p1);

  const auto loose = dir / "precompacted_1e5";
  const nlohmann::json s1 = test::run_roller_sample(
      loose, {"stages[1].cell.pressure=1", "stages[2].cell.pressure=1",
              "stages[4].cell.pressure=1", "stages[5].cell.servo.stress_scale=1"});
  EXPECT_NEAR(stage(s1, "settle").at("pressure_Pa").get<double>(), 1e5, 0.05e5);
  EXPECT_TRUE(stage(s1, "hold").at("solid").at("solid").get<bool>());
  const Reload r1 = reload(loose);
  EXPECT_EQ(r1.unsettled, 2);
  std::cout << "roller sample: Z* at rest " << held.at("coordination_nonrattler")
            << "; reloaded by 0.2, 0.4 %: p = " << r.p1 << ", " << r.p2
            << " Pa (precompacted to 1e5 Pa: " << r1.p1 << ", " << r1.p2 << " Pa, "
            << r1.unsettled << " holds at the cap)\n";
}

}  // namespace
}  // namespace fe2dem
