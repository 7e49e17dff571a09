// SPDX-License-Identifier: MIT
// Solid: post-processing of the last evaluated state - volume averages and cell fields
// from one cell integral, reactions, boundary and nodal displacements.
#include <cmath>

#include "base/error.h"
#include "macro/fe/petsc_check.h"
#include "macro/fe/solid.h"

namespace fe2dem {

Solid::Averages Solid::averages() const {
  // integral of sigma (9), volume, reference volume, plastic volumetric strain, points,
  // linearised points
  double loc[14] = {};
  for (const ElementIntegrator::CellIntegral& c : integrator_->cell_integrals()) {
    for (int i = 0; i < 9; ++i) loc[i] += c.tau(i / 3, i % 3);
    loc[9] += c.volume;
    loc[10] += c.volume0;
    loc[11] += c.plastic_volumetric_strain;
    loc[12] += c.points;
    loc[13] += c.linearised;
  }
  double glob[14];
  MPI_Allreduce(loc, glob, 14, MPI_DOUBLE, MPI_SUM, comm_);
  Averages a;
  for (int i = 0; i < 9; ++i) a.sigma(i / 3, i % 3) = glob[i] / glob[9];
  a.volume = glob[9];
  a.volume0 = glob[10];
  a.plastic_volumetric_strain = glob[11] / glob[10];
  a.linearised_fraction = glob[13] / glob[12];
  return a;
}

std::vector<Vec3> Solid::cell_centroids() const {
  std::vector<Vec3> out;
  const VertexCoordinates coords(mesh_->dm());
  const std::vector<PetscInt>& cv = mesh_->cell_vertices();
  const int nv = mesh_->nodes_per_cell();
  for (int c = 0; c < mesh_->local_cells(); ++c) {
    Vec3 x = Vec3::Zero();
    for (int k = 0; k < nv; ++k)
      for (int i = 0; i < mesh_->dim(); ++i) x[i] += coords(cv[std::size_t(c * nv + k)])[i] / nv;
    out.push_back(x);
  }
  return out;
}

Solid::CellFields Solid::cell_fields() const {
  CellFields f;
  for (const Vec3& x : cell_centroids()) f.centroid.insert(f.centroid.end(), {x[0], x[1], x[2]});
  for (const ElementIntegrator::CellIntegral& c : integrator_->cell_integrals()) {
    f.volume0.push_back(c.volume0);
    const Mat3 sig = c.tau / c.volume;
    for (const auto& [i, j] : {std::pair{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}})
      f.sigma.push_back(sig(i, j));
    f.p.push_back(-sig.trace() / 3);
    const Mat3 d = sig - sig.trace() / 3 * Mat3::Identity();
    f.q.push_back(std::sqrt(1.5 * (d.array() * d.array()).sum()));
    f.eps_vol.push_back(1 - c.volume / c.volume0);
    f.eps_vol_plastic.push_back(c.plastic_volumetric_strain / c.volume0);
    f.stored_energy.push_back(c.stored_energy);
    f.linearised_fraction.push_back(c.points > 0 ? double(c.linearised) / c.points : 0.0);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) f.F.push_back(c.F(i, j) / c.volume0);
  }
  return f;
}

std::vector<Vec3> Solid::reactions() {
  FE2DEM_CHECK(cache_ok_, "reactions() needs an evaluated state");
  integrator_->assemble_force(R_);
  return bnd_->sums(R_);
}

Vec3 Solid::boundary_displacement(std::size_t b) const { return bnd_->mean(b, X_); }

std::vector<std::pair<Vec3, Vec3>> Solid::nodal_displacements() const {
  std::vector<std::pair<Vec3, Vec3>> out;
  const VertexCoordinates coords(mesh_->dm());
  const PetscScalar* xa;
  FE2DEM_PETSC(VecGetArrayRead(X_, &xa));
  for (PetscInt v = mesh_->vertex_begin(); v < mesh_->vertex_end(); ++v) {
    const PetscInt g = mesh_->global_dof(v, 0);
    if (g < 0) continue;
    Vec3 X = Vec3::Zero(), u = Vec3::Zero();
    for (int i = 0; i < mesh_->dim(); ++i) {
      X[i] = coords(v)[i];
      u[i] = xa[g - mesh_->row_begin() + i];
    }
    out.emplace_back(X, u);
  }
  FE2DEM_PETSC(VecRestoreArrayRead(X_, &xa));
  return out;
}

}  // namespace fe2dem
