// SPDX-License-Identifier: MIT
// The F-bar element (macro/fe/integrator.h): Lame's thick-walled cylinder at near
// incompressibility, where the standard element locks and F-bar does not, and Newton's
// quadratic convergence with its consistent tangent on a non-homogeneous plastic problem.
// (The patch tests on distorted meshes are in test_solid.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "macro/fe/deck.h"
#include "macro/fe/solid.h"
#include "macro/material/cam_clay.h"
#include "tests/macro/fe/macro_helpers.h"

namespace fe2dem {
namespace {

const ::testing::Environment* const kPetsc =
    ::testing::AddGlobalTestEnvironment(new test::PetscEnvironment);

/// A quarter annulus a <= r <= b, 0 <= theta <= pi/2 of nr x nt quadrilaterals (Gmsh 2.2);
/// the inner arc is physical group 1, the outer one 2.
std::string quarter_annulus(double a, double b, int nr, int nt) {
  const auto id = [&](int i, int j) { return 1 + i + (nr + 1) * j; };
  std::ostringstream o;
  o.precision(17);
  o << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << (nr + 1) * (nt + 1) << "\n";
  for (int j = 0; j <= nt; ++j)
    for (int i = 0; i <= nr; ++i) {
      const double r = a + (b - a) * i / nr, th = 0.5 * std::numbers::pi * j / nt;
      // exact zeros on the symmetry planes
      const double x = j == nt ? 0.0 : r * std::cos(th), y = j == 0 ? 0.0 : r * std::sin(th);
      o << id(i, j) << " " << x << " " << y << " 0\n";
    }
  std::ostringstream e;
  int count = 0;
  for (int j = 0; j < nt; ++j)
    for (int i = 0; i < nr; ++i)
      e << ++count << " 3 2 1 1 " << id(i, j) << " " << id(i + 1, j) << " " << id(i + 1, j + 1) << " "
        << id(i, j + 1) << "\n";
  for (int j = 0; j < nt; ++j) e << ++count << " 1 2 1 1 " << id(0, j) << " " << id(0, j + 1) << "\n";
  for (int j = 0; j < nt; ++j) e << ++count << " 1 2 2 2 " << id(nr, j) << " " << id(nr, j + 1) << "\n";
  o << "$EndNodes\n$Elements\n" << count << "\n" << e.str() << "$EndElements\n";
  return o.str();
}

/// The inner arc's pressure of the plane-strain cylinder a <= r <= b whose inner radius is
/// displaced outwards by u0 and whose outer one is free (Lame: u = A r + B / r).
double lame_pressure(double E, double nu, double a, double b, double u0) {
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const double A = u0 / (a + (lambda + mu) * b * b / (mu * a));
  const double B = (lambda + mu) * A * b * b / mu;
  return -(2 * (lambda + mu) * A - 2 * mu * B / (a * a));
}

/// The pressure the inner arc carries in the FE solution: the x reaction of its nodes off
/// the y axis (the node on it shares its x dof with the symmetry plane) over a.
double fe_pressure(const std::string& element, double nu, int nr, int nt) {
  const double a = 0.1, b = 0.2, g = 1e-4;  // u = g X on the inner arc: u0 = g a
  std::ostringstream d;
  d << "mesh: {gmsh: {file: mesh.msh, dim: 2}}\n"
    << "element: " << element << "\n"
    << "material: {model: elastic, E: 1.0e6, nu: " << nu << "}\n"
    << "boundary:\n"
    << "  - {name: sym_x, where: {x: min}, displacement: {x: 0}}\n"
    << "  - {name: sym_y, where: {y: min}, displacement: {y: 0}}\n"
    << "  - {name: inner, where: {face_set: 1}, displacement: {gradient: [[" << g << ", 0, 0], [0, " << g
    << ", 0], [0, 0, 0]]}}\n"
    << "  - {name: inner_off_axis, where: {face_set: 1, within: {x: [0.001, 1]}}, displacement: {gradient: [[" << g
    << ", 0, 0], [0, " << g << ", 0], [0, 0, 0]]}}\n"
    << "steps: {end_time: 1, dt: 1}\n";
  const auto dir = test::scratch("fbar_cylinder");
  test::write_file(dir / "mesh.msh", quarter_annulus(a, b, nr, nt));
  const MacroDeck deck = load_macro_deck(test::write_file(dir / "deck.yaml", d.str()));
  HenckyCamClay proto(test::cam_clay_params(deck));
  Solid s(deck, proto, PETSC_COMM_WORLD);
  const Solid::StepResult r = s.solve(1, 1);
  EXPECT_TRUE(r.converged) << r.reason;
  s.accept();
  return s.reactions()[3][0] / a;
}

TEST(Fbar, ANearlyIncompressibleCylinderDoesNotLockAndConverges) {
  const double nu = 0.4999, p = lame_pressure(1.0e6, nu, 0.1, 0.2, 1e-5);
  const double coarse = fe_pressure("fbar", nu, 4, 6), fine = fe_pressure("fbar", nu, 8, 12);
  const double standard = fe_pressure("standard", nu, 8, 12);
  // Measured: -0.83 % on 4 x 6 cells, -0.21 % on 8 x 12 (-0.05 % on 16 x 24).
  EXPECT_LT(std::abs(fine / p - 1), 0.005) << "F-bar " << fine << " Pa against Lame's " << p;
  EXPECT_LT(std::abs(fine / p - 1), 0.5 * std::abs(coarse / p - 1)) << "coarse " << coarse << ", fine " << fine;
  // Full integration locks: the same mesh is 5 times too stiff (16.5 on 4 x 6, 2.0 on 16 x 24).
  EXPECT_GT(standard / p, 3) << "standard " << standard << " Pa against " << p;
  // A share theta < 1 locks in part: x1.40 at 0.9 (x1.038 at 0.99, x1.20 at 0.95).
  const double partial = fe_pressure("{fbar: 0.9}", nu, 8, 12);
  EXPECT_GT(partial / p, 1.3);
  EXPECT_LT(partial / p, 1.5);
}

TEST(Fbar, ACompressibleCylinderGivesWhatTheStandardElementGives) {
  const double nu = 0.3, p = lame_pressure(1.0e6, nu, 0.1, 0.2, 1e-5);
  const double fbar = fe_pressure("fbar", nu, 8, 12), standard = fe_pressure("standard", nu, 8, 12);
  // Measured: -0.23 % (F-bar) and -0.05 %.
  EXPECT_LT(std::abs(fbar / p - 1), 0.01) << fbar << " against " << p;
  EXPECT_LT(std::abs(standard / p - 1), 0.01) << standard << " against " << p;
}

const char* kHencky = R"(material: {model: elastic, E: 1.0e8, nu: 0.45}
)";

/// A distorted 2D or 3D mesh, the base fixed, the top pushed down by `push` and sideways
/// by a fifth of it over half its width, in 4 steps: every element deforms differently, so
/// the centre's coupling enters every Newton update. Newton's iterations must converge at
/// rate two, r_(k+1) <= C r_k^2 / r_0 (from 1e-2 r_0 on), in every step. Returns the mean
/// plastic volumetric strain.
double footing_converges_quadratically(int dim, const char* material, double push, double C,
                                     const char* element = "fbar") {
  const char* up = dim == 3 ? "z" : "y";
  std::ostringstream d;
  d << "mesh: {gmsh: {file: mesh.msh, dim: " << dim << "}}\n"
    << "element: " << element << "\n"
    << material << "boundary:\n"
    << "  - {name: base, where: {" << up << ": min}, displacement: {x: 0, y: 0" << (dim == 3 ? ", z: 0" : "") << "}}\n"
    << "  - {name: load, where: {" << up << ": max, within: {x: [0, 0.5]}}, displacement: {x: {rate: "
    << 0.2 * push << "}, " << up << ": {rate: " << -push << "}}}\n"
    << "steps: {end_time: 1, dt: 0.25}\n";
  const auto dir = test::scratch("fbar_newton" + std::to_string(dim));
  test::write_file(dir / "mesh.msh", test::distorted_gmsh(dim, 3));
  const MacroDeck deck = load_macro_deck(test::write_file(dir / "deck.yaml", d.str()));
  HenckyCamClay proto(test::cam_clay_params(deck));
  Solid s(deck, proto, PETSC_COMM_WORLD);
  int checked = 0;
  for (int k = 1; k <= 4; ++k) {
    const Solid::StepResult r = s.solve(0.25 * k, 0.25);
    EXPECT_TRUE(r.converged) << r.reason << " at step " << k << " (" << dim << "D)";
    if (!r.converged) return 0;
    s.accept();
    const auto& h = r.residual_norms;
    for (std::size_t i = 1; i + 1 < h.size(); ++i) {
      if (h[i] > 1e-2 * h[0] || h[i + 1] < 1e-10 * h[0]) continue;
      EXPECT_LE(h[i + 1] / h[0], C * std::pow(h[i] / h[0], 2)) << dim << "D step " << k << " iteration " << i + 1;
      ++checked;
    }
  }
  EXPECT_GE(checked, 4) << dim << "D";
  return s.averages().plastic_volumetric_strain;
}

TEST(Fbar, NewtonConvergesQuadraticallyUnderLargeElasticStrains) {
  // Hencky elasticity, strains up to ~20 %: no branch changes, so the constant is small.
  for (int dim : {2, 3}) footing_converges_quadratically(dim, kHencky, 0.2, 10);
  // A share theta < 1 of the centre's volume change.
  footing_converges_quadratically(2, kHencky, 0.2, 10, "{fbar: 0.9}");
}

TEST(Fbar, NewtonConvergesQuadraticallyOnAPlasticFooting) {
  // Cam Clay beyond yield: the plastic zone moves within a step, so the constant is larger
  // (the standard element shows the same, about 50-90); a tangent without the centre's
  // coupling does not converge at all.
  for (int dim : {2, 3}) {
    // the path is plastic: the layer dilates under the footing's shear (measured -0.015, -0.037)
    EXPECT_LT(footing_converges_quadratically(dim, test::kCamClay, 0.02, 200), -1e-3) << dim << "D";
  }
}

}  // namespace
}  // namespace fe2dem
