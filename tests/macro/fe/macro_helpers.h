// SPDX-License-Identifier: MIT
#pragma once
// Helpers of the macro tests: PETSc for the test process, decks and Gmsh meshes written to
// a scratch folder.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <filesystem>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "macro/fe/deck.h"
#include "macro/fe/petsc_check.h"
#include "macro/material/cam_clay_material.h"

namespace fe2dem::test {

/// The Cam Clay / elastic parameters of a deck's material.
inline std::shared_ptr<const CamClayParams> cam_clay_params(const MacroDeck& deck) {
  return dynamic_cast<const CamClayMaterial&>(*deck.material).params();
}

/// A Cam Clay material map (E = 1e8 Pa, M = 1, yield at 1e5 Pa) for small macro decks.
inline const char* const kCamClay = R"(
material:
  model: cam_clay
  E: 1.0e8
  nu: 0.3
  M: 1.0
  beta: 0.8
  K: 0.9
  hardening:
    points: [[0, 1.0e5], [0.05, 1.0e6], [0.5, 2.0e7]]
)";

/// PETSc (and MPI) once for the whole test binary.
class PetscEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    PetscBool init;
    PetscInitialized(&init);
    if (!init) ASSERT_EQ(PetscInitializeNoArguments(), 0);
    capture_petsc_errors();
  }
  void TearDown() override { PetscFinalize(); }
};

inline std::filesystem::path scratch(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("fe2dem_macro_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// The whole text of a file.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline std::string write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

/// A Gmsh 2.2 mesh of n^dim quadrilaterals/hexahedra on the unit square/cube whose interior
/// nodes, and the boundary nodes within their planes, are moved by up to 0.3 of a cell:
/// distorted, non-parallelogram elements with plane boundaries. Boundary faces z = 1
/// (y = 1 in 2D) form physical group 2.
inline std::string distorted_gmsh(int dim, int n) {
  const int m = n + 1;
  const int nodes = dim == 3 ? m * m * m : m * m;
  std::ostringstream o;
  o << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << nodes << "\n";
  const auto id = [&](int i, int j, int k) { return 1 + i + m * (j + m * k); };
  const double h = 1.0 / n;
  for (int k = 0; k < (dim == 3 ? m : 1); ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        double x[3] = {i * h, j * h, dim == 3 ? k * h : 0.0};
        const int idx[3] = {i, j, k};
        for (int d = 0; d < dim; ++d) {
          if (idx[d] == 0 || idx[d] == n) continue;  // stay on boundary planes
          x[d] += 0.3 * h * std::sin(1.7 * (i + 1) + 2.3 * (j + 1) * (d + 1) + 0.7 * (k + 1));
        }
        o << id(i, j, k) << " " << x[0] << " " << x[1] << " " << x[2] << "\n";
      }
  o << "$EndNodes\n$Elements\n";
  std::ostringstream e;
  int count = 0;
  if (dim == 3) {
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          e << ++count << " 5 2 1 1 " << id(i, j, k) << " " << id(i + 1, j, k) << " "
            << id(i + 1, j + 1, k) << " " << id(i, j + 1, k) << " " << id(i, j, k + 1) << " "
            << id(i + 1, j, k + 1) << " " << id(i + 1, j + 1, k + 1) << " " << id(i, j + 1, k + 1) << "\n";
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        e << ++count << " 3 2 2 2 " << id(i, j, n) << " " << id(i + 1, j, n) << " "
          << id(i + 1, j + 1, n) << " " << id(i, j + 1, n) << "\n";
  } else {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        e << ++count << " 3 2 1 1 " << id(i, j, 0) << " " << id(i + 1, j, 0) << " "
          << id(i + 1, j + 1, 0) << " " << id(i, j + 1, 0) << "\n";
    for (int i = 0; i < n; ++i)
      e << ++count << " 1 2 2 2 " << id(i, n, 0) << " " << id(i + 1, n, 0) << "\n";
  }
  o << count << "\n" << e.str() << "$EndElements\n";
  return o.str();
}

}  // namespace fe2dem::test
