// SPDX-License-Identifier: MIT
// The finite-strain solid: patch tests on distorted Gmsh meshes (2D and 3D, elastic and
// plastic), tractions and reactions in equilibrium, Gmsh face sets, Newton's quadratic
// convergence with the consistent tangent, and cut-backs that leave the committed state alone.
#include <gtest/gtest.h>

#include "macro/fe/deck.h"
#include "macro/fe/solid.h"
#include "macro/material/cam_clay.h"
#include "tests/macro/fe/macro_helpers.h"

#include <set>

namespace fe2dem {
namespace {

const ::testing::Environment* const kPetsc =
    ::testing::AddGlobalTestEnvironment(new test::PetscEnvironment);

using test::kCamClay;

const char* kElastic = R"(
material: {model: elastic, E: 1.0e6, nu: 0.3}
)";

MacroDeck deck_from(const std::string& name, const std::string& text,
                    const std::vector<std::string>& extra_files = {}) {
  const auto dir = test::scratch(name);
  for (std::size_t i = 0; i + 1 < extra_files.size(); i += 2)
    test::write_file(dir / extra_files[i], extra_files[i + 1]);
  return load_macro_deck(test::write_file(dir / "deck.yaml", text));
}

void patch_test(int dim, const char* material, double scale, const char* element = "standard") {
  // u = t G X on every boundary of a distorted mesh: the exact solution is homogeneous.
  Mat3 G;
  if (dim == 3)
    G << -0.05, 0.01, -0.02, 0.015, -0.04, 0.01, 0.005, 0.02, -0.06;
  else
    G << -0.05, 0.012, 0, 0.02, -0.07, 0, 0, 0, 0;
  G *= scale;
  std::ostringstream g;
  g << "[";
  for (int i = 0; i < 3; ++i)
    g << (i ? ", " : "") << "[" << G(i, 0) << ", " << G(i, 1) << ", " << G(i, 2) << "]";
  g << "]";
  std::ostringstream d;
  d << "mesh: {gmsh: {file: mesh.msh, dim: " << dim << "}}\nelement: " << element << "\n"
    << material << "boundary:\n";
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < dim; ++i)
    d << "  - {name: b" << axes[i] << ", where: {" << axes[i]
      << ": both}, displacement: {gradient: " << g.str() << "}}\n";
  d << "steps: {end_time: 1, dt: 0.25}\n";
  const MacroDeck deck = deck_from("patch" + std::to_string(dim), d.str(),
                                   {"mesh.msh", test::distorted_gmsh(dim, 3)});
  HenckyCamClay proto(test::cam_clay_params(deck));
  Solid s(deck, proto, PETSC_COMM_WORLD);
  HenckyCamClay ref(test::cam_clay_params(deck));
  MaterialResponse rr;
  Mat3 F = Mat3::Identity();
  for (double t : {0.25, 0.5, 0.75, 1.0}) {
    const Solid::StepResult r = s.solve(t, 0.25);
    ASSERT_TRUE(r.converged) << r.reason;
    s.accept();
    F = Mat3::Identity() + t * G;
    rr = ref.trial(F, 1);
    ref.commit();
  }
  int interior = 0;
  for (const auto& [X, u] : s.nodal_displacements()) {
    const Vec3 exact = G * X;
    EXPECT_LT((u - exact).norm(), 1e-11) << "node at " << X.transpose();
    bool inside = true;
    for (int i = 0; i < dim; ++i) inside = inside && X[i] > 1e-9 && X[i] < 1 - 1e-9;
    interior += inside;
  }
  EXPECT_EQ(interior, dim == 3 ? 8 : 4);
  const Mat3 sigma = rr.P * F.transpose() / F.determinant();
  const Solid::CellFields f = s.cell_fields();
  ASSERT_EQ(f.sigma.size(), std::size_t(6 * (dim == 3 ? 27 : 9)));
  const double smax = sigma.cwiseAbs().maxCoeff();
  for (std::size_t c = 0; c < f.p.size(); ++c) {
    const double* sc = &f.sigma[6 * c];
    const double e[6] = {sigma(0, 0), sigma(0, 1), sigma(0, 2), sigma(1, 1), sigma(1, 2), sigma(2, 2)};
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(sc[k], e[k], 1e-9 * smax) << "cell " << c;
  }
  if (test::cam_clay_params(deck)->plastic) EXPECT_TRUE(rr.plastic);
}

TEST(MacroSolid, PatchTest3DElastic) { patch_test(3, kElastic, 1.0); }
TEST(MacroSolid, PatchTest3DCamClayPlastic) { patch_test(3, kCamClay, 2.0); }
TEST(MacroSolid, PatchTest2DElastic) { patch_test(2, kElastic, 1.0); }
TEST(MacroSolid, PatchTest2DCamClayPlastic) { patch_test(2, kCamClay, 2.0); }
// F-bar's points all see the centre's volume change, which a homogeneous field has too.
TEST(MacroSolid, PatchTest3DCamClayPlasticFbar) { patch_test(3, kCamClay, 2.0, "fbar"); }
TEST(MacroSolid, PatchTest2DCamClayPlasticFbar) { patch_test(2, kCamClay, 2.0, "fbar"); }

TEST(MacroSolid, TractionBalancesReactionAndFaceSetsSelectTheFace) {
  // Bottom fixed, uniform nominal traction on the top: the bottom reaction is minus the
  // load (exact), and the Gmsh face set 2 (the top) gives the same solution as the plane.
  std::vector<std::vector<std::pair<Vec3, Vec3>>> sol;
  for (const char* where : {"{z: max}", "{face_set: 2}"}) {
    std::ostringstream d;
    d << "mesh: {gmsh: {file: mesh.msh, dim: 3}}\n" << kElastic << "boundary:\n"
      << "  - {name: bottom, where: {z: min}, displacement: {x: 0, y: 0, z: 0}}\n"
      << "  - {name: top, where: " << where << ", traction: {x: {rate: 2.0e3}, z: {rate: -1.0e4}}}\n"
      << "steps: {end_time: 1, dt: 0.5}\n";
    const MacroDeck deck = deck_from("traction", d.str(), {"mesh.msh", test::distorted_gmsh(3, 2)});
    HenckyCamClay proto(test::cam_clay_params(deck));
    Solid s(deck, proto, PETSC_COMM_WORLD);
    for (double t : {0.5, 1.0}) {
      const Solid::StepResult r = s.solve(t, 0.5);
      ASSERT_TRUE(r.converged) << r.reason;
      s.accept();
    }
    const std::vector<Vec3> reac = s.reactions();
    // The support's force on the body balances the load.
    EXPECT_NEAR(reac[0][0], -2.0e3, 1e-9 * 1e4);
    EXPECT_NEAR(reac[0][2], 1.0e4, 1e-9 * 1e4);
    sol.push_back(s.nodal_displacements());
  }
  ASSERT_EQ(sol[0].size(), sol[1].size());
  for (std::size_t i = 0; i < sol[0].size(); ++i)
    EXPECT_LT((sol[0][i].second - sol[1][i].second).norm(), 1e-14 + 1e-10 * sol[0][i].second.norm());
}

const char* kTriaxial = R"(
mesh: {box: {dim: 3, cells: [1, 1, 1], lower: [0, 0, 0], upper: [1, 1, 1]}}
boundary:
  - {name: sym_x, where: {x: min}, displacement: {x: 0}}
  - {name: sym_y, where: {y: min}, displacement: {y: 0}}
  - {name: bottom, where: {z: min}, displacement: {z: 0}}
  - {name: conf_x, where: {x: max}, traction: {x: {table: [[0, 0], [1, -3.0e5]]}}}
  - {name: conf_y, where: {y: max}, traction: {y: {table: [[0, 0], [1, -3.0e5]]}}}
  - {name: conf_z, where: {z: max}, traction: {z: {table: [[0, 0], [1, -3.0e5]]}}}
steps: {end_time: 2, dt: 0.1}
)";

TEST(MacroSolid, NewtonConvergesQuadraticallyWithTheConsistentTangent) {
  // Isotropic loading beyond the yield stress, then further plastic loading with a
  // deviatoric part (larger top load): every plastic step's Newton iterations converge at
  // rate two, r_{k+1} <= C r_k^2 / r_0, down to the floor the local return's tolerance
  // leaves (about 1e-11 of r_0).
  std::string text = std::string(kTriaxial) + kCamClay;
  const std::string from = "[[0, 0], [1, -3.0e5]]}}}\n  - {name: conf_z";
  text.replace(text.find("conf_z, where: {z: max}, traction: {z: {table: [[0, 0], [1, -3.0e5]]}}}"),
               std::string("conf_z, where: {z: max}, traction: {z: {table: [[0, 0], [1, -3.0e5]]}}}").size(),
               "conf_z, where: {z: max}, traction: {z: {table: [[0, 0], [1, -3.0e5], [2, -5.0e5]]}}}");
  const MacroDeck deck = deck_from("newton", text);
  HenckyCamClay proto(test::cam_clay_params(deck));
  Solid s(deck, proto, PETSC_COMM_WORLD);
  int checked = 0;
  for (int k = 1; k <= 20; ++k) {
    const Solid::StepResult r = s.solve(0.1 * k, 0.1);
    ASSERT_TRUE(r.converged) << r.reason << " at step " << k;
    s.accept();
    const auto& h = r.residual_norms;
    for (std::size_t i = 1; i + 1 < h.size(); ++i) {
      if (h[i] > 1e-2 * h[0] || h[i + 1] < 1e-10 * h[0]) continue;
      EXPECT_LE(h[i + 1] / h[0], 10 * std::pow(h[i] / h[0], 2))
          << "step " << k << " iteration " << i + 1;
      ++checked;
    }
  }
  EXPECT_GE(checked, 5);
  const Solid::Averages a = s.averages();
  EXPECT_GT(a.plastic_volumetric_strain, 0.01);  // the path was plastic
}

TEST(MacroSolid, MatrixFreeRetryReachesTheAssembledSolution) {
  // The retry's operator is the residual's directional difference, preconditioned by the
  // assembled Jacobian: on a plastic path it converges to the solution of Newton on the
  // assembled Jacobian (to the tolerance), and the solver returns to the assembled operator.
  const std::string text = std::string(kTriaxial) + kCamClay;
  const MacroDeck deck = deck_from("matrix_free", text);
  HenckyCamClay proto(test::cam_clay_params(deck));
  Solid a(deck, proto, PETSC_COMM_WORLD), b(deck, proto, PETSC_COMM_WORLD);
  ASSERT_TRUE(b.direct_solver());
  for (int k = 1; k <= 8; ++k) {
    ASSERT_TRUE(a.solve(0.1 * k, 0.1).converged);
    a.accept();
    const Solid::StepResult r = b.solve(0.1 * k, 0.1, k % 2 == 1);  // every other step matrix-free
    ASSERT_TRUE(r.converged) << r.reason << " at step " << k;
    b.accept();
  }
  EXPECT_EQ(b.linear_solver().rfind("preonly", 0), 0u) << b.linear_solver();
  const auto ua = a.nodal_displacements(), ub = b.nodal_displacements();
  double du = 0, umax = 0;
  for (std::size_t i = 0; i < ua.size(); ++i) {
    du = std::max(du, (ua[i].second - ub[i].second).norm());
    umax = std::max(umax, ua[i].second.norm());
  }
  EXPECT_LT(du, 1e-8 * umax);
  EXPECT_GT(a.averages().plastic_volumetric_strain, 0.005);  // the path was plastic
  EXPECT_NEAR(a.averages().plastic_volumetric_strain, b.averages().plastic_volumetric_strain,
              1e-8 * a.averages().plastic_volumetric_strain);
}

TEST(MacroSolid, RejectedStepsLeaveTheCommittedStateUnchanged) {
  // A step solved, rejected and solved again gives bit-for-bit the result of a fresh solve.
  const std::string text = std::string(kTriaxial) + kCamClay;
  const MacroDeck deck = deck_from("reject", text);
  HenckyCamClay proto(test::cam_clay_params(deck));
  Solid a(deck, proto, PETSC_COMM_WORLD), b(deck, proto, PETSC_COMM_WORLD);
  for (int k = 1; k <= 12; ++k) {
    ASSERT_TRUE(a.solve(0.1 * k, 0.1).converged);
    a.accept();
    ASSERT_TRUE(b.solve(0.1 * k, 0.1).converged);
    if (k % 3 == 0) {
      ASSERT_TRUE(b.solve(0.1 * k + 0.35, 0.45).converged);  // a much larger trial step...
      b.reject();                                            // ... thrown away
      ASSERT_TRUE(b.solve(0.1 * k, 0.1).converged);
    }
    b.accept();
  }
  const auto ua = a.nodal_displacements(), ub = b.nodal_displacements();
  for (std::size_t i = 0; i < ua.size(); ++i) EXPECT_EQ(ua[i].second, ub[i].second);
  EXPECT_EQ(a.averages().plastic_volumetric_strain, b.averages().plastic_volumetric_strain);
}

}  // namespace
}  // namespace fe2dem

namespace fe2dem {
namespace {

TEST(MacroSolid, LayerMeshIsGradedGeometrically) {
  // 4 cells over the thickness, top cell 8 times the bottom one: thicknesses h, 2h, 4h, 8h.
  const MacroDeck deck = deck_from("layer", std::string(R"(
mesh: {layer: {dim: 2, cells: [2, 4], lower: [0, 0], upper: [1, 1.5], grading: 8}}
material: {model: elastic, E: 1.0e6, nu: 0.3}
boundary:
  - {name: base, where: {y: min}, displacement: {x: 0, y: 0}}
  - {name: top, where: {y: max}, displacement: {y: {rate: -0.01}}}
steps: {end_time: 1, dt: 1}
)"));
  HenckyCamClay proto(test::cam_clay_params(deck));
  Solid s(deck, proto, PETSC_COMM_WORLD);
  std::set<double> ys;
  for (const auto& [X, u] : s.nodal_displacements()) ys.insert(std::round(X[1] * 1e12) / 1e12);
  ASSERT_EQ(ys.size(), 5u);
  const std::vector<double> y(ys.begin(), ys.end());
  const double h = 1.5 / 15;  // h (1 + 2 + 4 + 8) = 1.5
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(y[k + 1] - y[k], h * std::pow(2.0, k), 1e-12);
  ASSERT_TRUE(s.solve(1, 1).converged);
}

}  // namespace
}  // namespace fe2dem
