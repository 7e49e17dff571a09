// SPDX-License-Identifier: MIT
#include "macro/fe/boundaries.h"

#include <algorithm>
#include <cmath>

#include "base/error.h"
#include "macro/fe/petsc_check.h"

namespace fe2dem {

Boundaries::Boundaries(const MacroDeck& deck, const FeMesh& mesh)
    : comm_(mesh.comm()), dim_(mesh.dim()), rstart_(mesh.row_begin()), specs_(deck.boundary) {
  released_.assign(specs_.size(), 0);
  rows_.assign(specs_.size(), {});
  comps_.assign(specs_.size(), {});
  traction_unit_.assign(specs_.size(), {nullptr, nullptr, nullptr});
  const VertexCoordinates coords(mesh.dm());
  for (std::size_t b = 0; b < specs_.size(); ++b) {
    const BoundarySpec& s = specs_[b];
    const std::vector<char> on = select_nodes(s, deck, mesh);
    for (PetscInt v = mesh.vertex_begin(); v < mesh.vertex_end(); ++v) {
      if (!on[v - mesh.vertex_begin()]) continue;
      Vec3 X = Vec3::Zero();
      for (int i = 0; i < dim_; ++i) X[i] = coords(v)[i];
      for (int i = 0; i < dim_; ++i) {
        if (!s.component[i]) continue;
        const PetscInt row = mesh.global_dof(v, i);
        if (row < 0) continue;  // owned by another rank
        if (s.kind == BoundarySpec::Kind::Displacement)
          constraint_map_[row] = Constraint{row, static_cast<int>(b), i, X};
        rows_[b].push_back(row);
        comps_[b].push_back(i);
      }
    }
    if (s.kind == BoundarySpec::Kind::Traction) traction_loads(b, on, mesh);
  }
  rebuild_constraints();
}

Boundaries::~Boundaries() {
  for (auto& t : traction_unit_)
    for (Vec& v : t) VecDestroy(&v);
}

std::vector<char> select_nodes(const BoundarySpec& s, const MacroDeck& deck, const FeMesh& mesh) {
  const int dim_ = mesh.dim();
  const MPI_Comm comm_ = mesh.comm();
  const double* lo = mesh.lower();
  const double* hi = mesh.upper();
  double diag = 0;
  for (int i = 0; i < dim_; ++i) diag += (hi[i] - lo[i]) * (hi[i] - lo[i]);
  const double tol = 1e-9 * std::sqrt(diag);
  const PetscInt vstart = mesh.vertex_begin(), vend = mesh.vertex_end();
  std::vector<char> on(static_cast<std::size_t>(vend - vstart), 0);
  if (s.face_set >= 0) {
    DMLabel label;
    FE2DEM_PETSC(DMGetLabel(mesh.dm(), "Face Sets", &label));
    if (!label)
      FE2DEM_FAIL(deck.file << ": boundary '" << s.name << "' names face_set " << s.face_set
                            << " but the mesh has no face sets (Gmsh physical groups)");
    IS is;
    FE2DEM_PETSC(DMLabelGetStratumIS(label, s.face_set, &is));
    long count = 0;
    if (is) {
      PetscInt n;
      const PetscInt* faces;
      FE2DEM_PETSC(ISGetLocalSize(is, &n));
      FE2DEM_PETSC(ISGetIndices(is, &faces));
      for (PetscInt i = 0; i < n; ++i) {
        PetscInt* cl = nullptr;
        PetscInt ncl;
        FE2DEM_PETSC(DMPlexGetTransitiveClosure(mesh.dm(), faces[i], PETSC_TRUE, &ncl, &cl));
        for (PetscInt k = 0; k < ncl; ++k)
          if (cl[2 * k] >= vstart && cl[2 * k] < vend) on[cl[2 * k] - vstart] = 1;
        FE2DEM_PETSC(DMPlexRestoreTransitiveClosure(mesh.dm(), faces[i], PETSC_TRUE, &ncl, &cl));
      }
      count = n;
      FE2DEM_PETSC(ISRestoreIndices(is, &faces));
      FE2DEM_PETSC(ISDestroy(&is));
    }
    MPI_Allreduce(MPI_IN_PLACE, &count, 1, MPI_LONG, MPI_SUM, comm_);
    if (count == 0)
      FE2DEM_FAIL(deck.file << ": boundary '" << s.name << "': face_set " << s.face_set
                            << " has no faces in " << deck.mesh.file);
  }
  const VertexCoordinates coords(mesh.dm());
  for (PetscInt v = vstart; v < vend; ++v) {
    const PetscScalar* xv = coords(v);
    bool hit = on[v - vstart];
    if (s.face_set < 0) {
      const double x = xv[s.axis];
      switch (s.side) {
        case BoundarySpec::Side::Min: hit = std::abs(x - lo[s.axis]) < tol; break;
        case BoundarySpec::Side::Max: hit = std::abs(x - hi[s.axis]) < tol; break;
        case BoundarySpec::Side::Both:
          hit = std::abs(x - lo[s.axis]) < tol || std::abs(x - hi[s.axis]) < tol;
          break;
        case BoundarySpec::Side::At: hit = std::abs(x - s.at) < tol; break;
      }
    }
    for (int i = 0; i < dim_; ++i)
      if (s.within[i] && (xv[i] < (*s.within[i])[0] - tol || xv[i] > (*s.within[i])[1] + tol))
        hit = false;
    on[v - vstart] = hit;
  }
  long count = std::count(on.begin(), on.end(), 1);
  MPI_Allreduce(MPI_IN_PLACE, &count, 1, MPI_LONG, MPI_SUM, comm_);
  if (count == 0)
    FE2DEM_FAIL(deck.file << ": boundary '" << s.name << "' selects no node of the mesh (check its 'where')");
  return on;
}

// The nodal areas of the cell faces on a boundary (a face is on it when all its nodes
// are): the integral of each node's shape function over those faces, on the reference
// configuration.
Vec face_areas(const std::vector<char>& on, const FeMesh& mesh) {
  const int dim = mesh.dim();
  Vec areas;
  FE2DEM_PETSC(DMCreateGlobalVector(mesh.dm(), &areas));
  FE2DEM_PETSC(VecSet(areas, 0));
  const ReferenceElement& ref = mesh.element();
  const int nn = ref.nodes;
  const std::vector<PetscInt>& cv = mesh.cell_vertices();
  const std::vector<PetscInt>& cg = mesh.cell_global_dofs();
  const VertexCoordinates coords(mesh.dm());
  Eigen::VectorXd N;
  Eigen::MatrixXd dN;
  const double g = 1 / std::sqrt(3.0);
  for (int c = 0; c < mesh.local_cells(); ++c) {
    Eigen::MatrixXd Xe(nn, dim);
    for (int a = 0; a < nn; ++a) {
      const PetscScalar* x = coords(cv[c * nn + a]);
      for (int i = 0; i < dim; ++i) Xe(a, i) = x[i];
    }
    for (int k = 0; k < dim; ++k)
      for (const double side : {-1.0, 1.0}) {
        bool all = true;
        for (int a = 0; a < nn && all; ++a)
          if (ref.node_xi[a][k] == side && !on[cv[c * nn + a] - mesh.vertex_begin()]) all = false;
        if (!all) continue;
        // Gauss points on the face xi_k = side.
        std::vector<Eigen::Vector3d> pts;
        const int o1 = (k + 1) % dim, o2 = (k + 2) % dim;
        for (double u : {-g, g})
          for (double w : (dim == 3 ? std::vector<double>{-g, g} : std::vector<double>{0.0})) {
            Eigen::Vector3d xi = Eigen::Vector3d::Zero();
            xi[k] = side;
            xi[o1] = u;
            if (dim == 3) xi[o2] = w;
            pts.push_back(xi);
          }
        std::vector<double> fe(static_cast<std::size_t>(nn), 0.0);
        for (const auto& xi : pts) {
          ref.shape(xi, N, dN);
          const Eigen::MatrixXd T = Xe.transpose() * dN;  // columns dX/dxi_j
          const double dA = dim == 3 ? Eigen::Vector3d(T.col(o1)).cross(Eigen::Vector3d(T.col(o2))).norm()
                                     : T.col(o1).norm();
          for (int a = 0; a < nn; ++a) fe[a] += N[a] * dA;
        }
        for (int a = 0; a < nn; ++a)
          if (fe[a] != 0)
            for (int i = 0; i < dim; ++i)
              FE2DEM_PETSC(VecSetValue(areas, cg[c * nn + a] + i, fe[a], ADD_VALUES));
      }
  }
  FE2DEM_PETSC(VecAssemblyBegin(areas));
  FE2DEM_PETSC(VecAssemblyEnd(areas));
  return areas;
}

// Unit nodal loads of each named component: the face areas in that component's rows.
void Boundaries::traction_loads(std::size_t b, const std::vector<char>& on, const FeMesh& mesh) {
  Vec areas = face_areas(on, mesh);
  PetscInt n;
  FE2DEM_PETSC(VecGetLocalSize(areas, &n));
  for (int i = 0; i < dim_; ++i) {
    if (!specs_[b].component[i]) continue;
    FE2DEM_PETSC(VecDuplicate(areas, &traction_unit_[b][i]));
    const PetscScalar* a;
    PetscScalar* u;
    FE2DEM_PETSC(VecGetArrayRead(areas, &a));
    FE2DEM_PETSC(VecGetArray(traction_unit_[b][i], &u));
    for (PetscInt r = 0; r < n; ++r) u[r] = r % dim_ == i ? a[r] : 0.0;  // rows are node-major
    FE2DEM_PETSC(VecRestoreArray(traction_unit_[b][i], &u));
    FE2DEM_PETSC(VecRestoreArrayRead(areas, &a));
  }
  FE2DEM_PETSC(VecDestroy(&areas));
}

void Boundaries::release(std::size_t b) {
  released_[b] = 1;
  rebuild_constraints();
}

void Boundaries::set_released(const std::vector<char>& flags) {
  FE2DEM_ASSERT(flags.size() == released_.size(), flags.size() << " released flags for " << released_.size() << " boundaries");
  released_ = flags;
  rebuild_constraints();
}

void Boundaries::rebuild_constraints() {
  constraints_.clear();
  for (const auto& [row, c] : constraint_map_)
    if (!released_[c.boundary]) constraints_.push_back(c);
}

bool Boundaries::pulls(std::size_t b, const Vec3& reaction) const {
  const BoundarySpec& s = specs_[b];
  if (!s.unilateral || released_[b]) return false;
  // The internal force on the boundary's nodes points into the body while the body pushes
  // on the platen; along the outward normal it means the body pulls.
  const double outward = s.side == BoundarySpec::Side::Max ? 1.0 : -1.0;
  return outward * reaction[s.axis] > 0;
}

Vec3 Boundaries::value(std::size_t b, double t) const {
  Vec3 v = Vec3::Zero();
  for (int i = 0; i < dim_; ++i)
    if (specs_[b].component[i]) v[i] = specs_[b].component[i]->at(t);
  return v;
}

void Boundaries::set_values(Vec X, double t) const {
  PetscScalar* xa;
  FE2DEM_PETSC(VecGetArray(X, &xa));
  for (const Constraint& c : constraints_) xa[c.row - rstart_] = specs_[c.boundary].value(c.comp, c.X, t);
  FE2DEM_PETSC(VecRestoreArray(X, &xa));
}

void Boundaries::constrain_residual(Vec f, Vec x, double t, double scale) const {
  PetscScalar* fa;
  const PetscScalar* xa;
  FE2DEM_PETSC(VecGetArray(f, &fa));
  FE2DEM_PETSC(VecGetArrayRead(x, &xa));
  for (const Constraint& c : constraints_) {
    const PetscInt i = c.row - rstart_;
    fa[i] = scale * (xa[i] - specs_[c.boundary].value(c.comp, c.X, t));
  }
  FE2DEM_PETSC(VecRestoreArrayRead(x, &xa));
  FE2DEM_PETSC(VecRestoreArray(f, &fa));
}

void Boundaries::constrain_jacobian(Mat A, double scale) const {
  std::vector<PetscInt> rows;
  rows.reserve(constraints_.size());
  for (const Constraint& c : constraints_) rows.push_back(c.row);
  FE2DEM_PETSC(MatZeroRowsColumns(A, static_cast<PetscInt>(rows.size()), rows.data(), scale, nullptr, nullptr));
}

void Boundaries::external_force(Vec f, double t) const {
  FE2DEM_PETSC(VecSet(f, 0));
  for (std::size_t b = 0; b < specs_.size(); ++b)
    for (int i = 0; i < dim_; ++i)
      if (traction_unit_[b][i]) FE2DEM_PETSC(VecAXPY(f, specs_[b].component[i]->at(t), traction_unit_[b][i]));
}

Vec3 Boundaries::mean(std::size_t b, Vec x) const {
  double loc[6] = {}, glob[6];
  const PetscScalar* xa;
  FE2DEM_PETSC(VecGetArrayRead(x, &xa));
  for (std::size_t j = 0; j < rows_[b].size(); ++j) {
    loc[comps_[b][j]] += xa[rows_[b][j] - rstart_];
    loc[3 + comps_[b][j]] += 1;
  }
  FE2DEM_PETSC(VecRestoreArrayRead(x, &xa));
  MPI_Allreduce(loc, glob, 6, MPI_DOUBLE, MPI_SUM, comm_);
  Vec3 u = Vec3::Zero();
  for (int i = 0; i < 3; ++i)
    if (glob[3 + i] > 0) u[i] = glob[i] / glob[3 + i];
  return u;
}

std::vector<Vec3> Boundaries::sums(Vec f) const {
  const PetscScalar* fa;
  FE2DEM_PETSC(VecGetArrayRead(f, &fa));
  std::vector<double> loc(3 * specs_.size(), 0.0), glob(loc.size());
  for (std::size_t b = 0; b < specs_.size(); ++b)
    for (std::size_t j = 0; j < rows_[b].size(); ++j) loc[3 * b + comps_[b][j]] += fa[rows_[b][j] - rstart_];
  FE2DEM_PETSC(VecRestoreArrayRead(f, &fa));
  MPI_Allreduce(loc.data(), glob.data(), static_cast<int>(loc.size()), MPI_DOUBLE, MPI_SUM, comm_);
  std::vector<Vec3> out(specs_.size(), Vec3::Zero());
  for (std::size_t b = 0; b < specs_.size(); ++b) out[b] = Vec3(glob[3 * b], glob[3 * b + 1], glob[3 * b + 2]);
  return out;
}

}  // namespace fe2dem
