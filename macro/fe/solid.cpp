// SPDX-License-Identifier: MIT
#include "macro/fe/solid.h"

#include <petscdmplex.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>

#include "macro/fe/gather.h"
#include "macro/fe/petsc_check.h"
#include "base/clock.h"
#include "base/error.h"
#include "base/hash.h"

// A public PETSc function (manual page PetscObjectStateGet) that 3.18 declares only in
// petsc/private/petscimpl.h.
PETSC_EXTERN PetscErrorCode PetscObjectStateGet(PetscObject, PetscObjectState*);

namespace fe2dem {

namespace {

std::vector<std::unique_ptr<MaterialPoint>> one(const MaterialPoint& p) {
  std::vector<std::unique_ptr<MaterialPoint>> v;
  v.push_back(p.clone());
  return v;
}

/// Global index of a dof from a global-section offset (ghosts are stored as -(off+1)).
PetscInt decode(PetscInt off) { return off >= 0 ? off : -(off + 1); }

}  // namespace

Solid::Solid(const MacroDeck& deck, const std::vector<std::unique_ptr<MaterialPoint>>& prototypes,
             MPI_Comm comm, const std::string& extra_petsc_options)
    : comm_(comm), specs_(deck.boundary) {
  FE2DEM_CHECK(!prototypes.empty(), "a solid needs at least one material prototype");
  build_mesh(deck);
  PetscReal lo[3], hi[3];
  FE2DEM_PETSC(DMGetBoundingBox(dm_, lo, hi));
  double L = 0;
  for (int i = 0; i < dim_; ++i) L = std::max(L, double(hi[i] - lo[i]));
  // The prototype of a Gauss point: a hash of its cell's centroid (rounded to 1e-9 of the
  // mesh's size) and its index in the cell, so that the assignment of variants depends
  // neither on the cell numbering nor on the number of ranks.
  mp_.reserve(static_cast<std::size_t>(ncells_ * nq_));
  {
    const VertexCoordinates coords(dm_);
    const int nn = ref_->nodes;
    for (int c = 0; c < ncells_; ++c) {
      std::uint64_t key = 0x9e3779b97f4a7c15ULL;
      for (int i = 0; i < dim_; ++i) {
        double x = 0;
        for (int a = 0; a < nn; ++a) x += coords(cell_vertices_[c * nn + a])[i];
        key = splitmix64(key ^ std::uint64_t(std::llround((x / nn - lo[i]) / (1e-9 * L))));
      }
      for (int g = 0; g < nq_; ++g)
        mp_.push_back(prototypes[splitmix64(key ^ std::uint64_t(g)) % prototypes.size()]->clone());
    }
  }
  const MaterialPoint& prototype = *prototypes[0];
  resp_.resize(mp_.size());
  F_.assign(mp_.size(), Mat3::Identity());
  build_boundaries(deck);
  // Force scale for the absolute Newton tolerance: the material's stiffness times the
  // mesh's cross-section.
  const double E = prototype.stiffness_scale();
  force_scale_ = E * std::pow(L, dim_ - 1);
  // Constrained rows carry the stiffness of one element (E h^(dim-2)) instead of 1, so that
  // they do not stand out by 1e6 from the rest of the matrix (AMG and Krylov suffer).
  double vol = 0;
  for (double w : wdet_) vol += w;
  MPI_Allreduce(MPI_IN_PLACE, &vol, 1, MPI_DOUBLE, MPI_SUM, comm_);
  const double h = std::pow(vol / double(global_cells_), 1.0 / dim_);
  bc_scale_ = E * std::pow(h, dim_ - 2);
  max_iterations_ = deck.steps.max_iterations;
  // A trial's stress is known to its stress resolution; the residual cannot be resolved
  // below that fraction of the element forces, and Newton stops at a few times it.
  force_tolerance_ = deck.steps.force_tolerance.value_or(3 * prototype.stress_resolution());
  configure_solver(deck.petsc_options + " " + extra_petsc_options);
}

Solid::Solid(const MacroDeck& deck, const MaterialPoint& prototype, MPI_Comm comm,
             const std::string& extra_petsc_options)
    : Solid(deck, one(prototype), comm, extra_petsc_options) {}

Solid::~Solid() {
  SNESDestroy(&snes_);
  MatDestroy(&J_);
  VecDestroy(&X_);
  VecDestroy(&Xn_);
  VecDestroy(&Xprev_);
  VecDestroy(&R_);
  VecDestroy(&Xloc_);
  VecDestroy(&fext_);
  for (auto& t : traction_unit_)
    for (Vec& v : t) VecDestroy(&v);
  DMDestroy(&dm_);
}

void Solid::build_mesh(const MacroDeck& deck) {
  const MeshSpec& ms = deck.mesh;
  dim_ = ms.dim;
  DM dm = nullptr;
  if (ms.kind == "gmsh") {
    FE2DEM_PETSC(DMPlexCreateFromFile(comm_, ms.file.c_str(), "fe2dem", PETSC_TRUE, &dm));
    PetscInt d;
    FE2DEM_PETSC(DMGetDimension(dm, &d));
    if (d != dim_) {
      DMDestroy(&dm);
      FE2DEM_FAIL(deck.file << ": mesh.gmsh.dim is " << dim_ << " but " << ms.file << " is a "
                            << d << "D mesh");
    }
  } else {
    PetscInt faces[3];
    PetscReal lo[3], hi[3];
    for (int i = 0; i < dim_; ++i) {
      faces[i] = ms.cells[i];
      lo[i] = ms.lower[i];
      hi[i] = ms.upper[i];
    }
    FE2DEM_PETSC(DMPlexCreateBoxMesh(comm_, dim_, PETSC_FALSE, faces, lo, hi, nullptr, PETSC_TRUE, &dm));
    if (ms.kind == "layer" && ms.grading != 1.0) {
      // Geometric grading along the last axis: cell thicknesses in ratio `grading` from the
      // bottom cell to the top one.
      const int n = ms.cells[dim_ - 1];
      const double q = n > 1 ? std::pow(ms.grading, 1.0 / (n - 1)) : 1.0;
      Vec c;
      FE2DEM_PETSC(DMGetCoordinates(dm, &c));
      PetscInt len;
      PetscScalar* a;
      FE2DEM_PETSC(VecGetLocalSize(c, &len));
      FE2DEM_PETSC(VecGetArray(c, &a));
      const double z0 = ms.lower[dim_ - 1], h = ms.upper[dim_ - 1] - z0;
      for (PetscInt i = dim_ - 1; i < len; i += dim_) {
        const double s = (a[i] - z0) / h;
        const double k = std::round(s * n);
        if (q != 1.0) a[i] = z0 + h * (std::pow(q, k) - 1) / (std::pow(q, n) - 1);
      }
      FE2DEM_PETSC(VecRestoreArray(c, &a));
      FE2DEM_PETSC(DMSetCoordinates(dm, c));
    }
  }
  DM dist = nullptr;
  FE2DEM_PETSC(DMPlexDistribute(dm, 0, nullptr, &dist));
  if (dist) {
    DMDestroy(&dm);
    dm = dist;
  }
  dm_ = dm;
  ref_ = &ReferenceElement::get(dim_);
  nq_ = static_cast<int>(ref_->gauss_w.size());

  // One displacement vector of dim components on every vertex.
  PetscInt pStart, pEnd, vEnd, cStart, cEnd;
  FE2DEM_PETSC(DMPlexGetChart(dm_, &pStart, &pEnd));
  FE2DEM_PETSC(DMPlexGetDepthStratum(dm_, 0, &vstart_, &vEnd));
  FE2DEM_PETSC(DMPlexGetHeightStratum(dm_, 0, &cStart, &cEnd));
  PetscSection s;
  FE2DEM_PETSC(PetscSectionCreate(comm_, &s));
  FE2DEM_PETSC(PetscSectionSetChart(s, pStart, pEnd));
  for (PetscInt v = vstart_; v < vEnd; ++v) FE2DEM_PETSC(PetscSectionSetDof(s, v, dim_));
  FE2DEM_PETSC(PetscSectionSetUp(s));
  FE2DEM_PETSC(DMSetLocalSection(dm_, s));
  FE2DEM_PETSC(PetscSectionDestroy(&s));
  FE2DEM_PETSC(DMGetLocalSection(dm_, &lsec_));
  FE2DEM_PETSC(DMGetGlobalSection(dm_, &gsec_));
  FE2DEM_PETSC(DMSetMatType(dm_, MATAIJ));
  FE2DEM_PETSC(DMCreateMatrix(dm_, &J_));
  FE2DEM_PETSC(DMCreateGlobalVector(dm_, &X_));
  FE2DEM_PETSC(VecDuplicate(X_, &Xn_));
  FE2DEM_PETSC(VecDuplicate(X_, &Xprev_));
  FE2DEM_PETSC(VecDuplicate(X_, &R_));
  FE2DEM_PETSC(VecDuplicate(X_, &fext_));
  FE2DEM_PETSC(DMCreateLocalVector(dm_, &Xloc_));
  FE2DEM_PETSC(VecSet(X_, 0));
  FE2DEM_PETSC(VecSet(Xn_, 0));
  FE2DEM_PETSC(VecSet(Xprev_, 0));
  FE2DEM_PETSC(VecSet(fext_, 0));
  PetscInt rend, nglob;
  FE2DEM_PETSC(VecGetOwnershipRange(X_, &rstart_, &rend));
  FE2DEM_PETSC(VecGetSize(X_, &nglob));
  global_dofs_ = nglob;

  // Element connectivity and reference geometry.
  ncells_ = static_cast<int>(cEnd - cStart);
  long nc = ncells_;
  MPI_Allreduce(MPI_IN_PLACE, &nc, 1, MPI_LONG, MPI_SUM, comm_);
  global_cells_ = nc;
  const int nn = ref_->nodes;
  cell_vertices_.resize(static_cast<std::size_t>(ncells_ * nn));
  cell_ldof_.resize(cell_vertices_.size());
  cell_gdof_.resize(cell_vertices_.size());
  dNdX_.resize(static_cast<std::size_t>(ncells_ * nq_ * nn * dim_));
  wdet_.resize(static_cast<std::size_t>(ncells_ * nq_));
  const VertexCoordinates coords(dm_);
  Eigen::VectorXd N;
  Eigen::MatrixXd dN;
  for (int c = 0; c < ncells_; ++c) {
    PetscInt* closure = nullptr;
    PetscInt ncl;
    FE2DEM_PETSC(DMPlexGetTransitiveClosure(dm_, cStart + c, PETSC_TRUE, &ncl, &closure));
    int a = 0;
    for (PetscInt k = 0; k < ncl; ++k) {
      const PetscInt p = closure[2 * k];
      if (p < vstart_ || p >= vEnd) continue;
      FE2DEM_CHECK(a < nn, "cell " << c << " has more than " << nn << " vertices");
      cell_vertices_[c * nn + a] = p;
      PetscInt off, goff;
      FE2DEM_PETSC(PetscSectionGetOffset(lsec_, p, &off));
      FE2DEM_PETSC(PetscSectionGetOffset(gsec_, p, &goff));
      cell_ldof_[c * nn + a] = off;
      cell_gdof_[c * nn + a] = decode(goff);
      ++a;
    }
    FE2DEM_PETSC(DMPlexRestoreTransitiveClosure(dm_, cStart + c, PETSC_TRUE, &ncl, &closure));
    FE2DEM_CHECK(a == nn, "cell " << c << " has " << a << " vertices; the solver takes "
                                  << (dim_ == 3 ? "hexahedra (8)" : "quadrilaterals (4)"));
    Eigen::MatrixXd Xe(nn, dim_);
    for (int b = 0; b < nn; ++b) {
      const PetscScalar* x = coords(cell_vertices_[c * nn + b]);
      for (int i = 0; i < dim_; ++i) Xe(b, i) = x[i];
    }
    for (int g = 0; g < nq_; ++g) {
      ref_->shape(ref_->gauss_xi[g], N, dN);
      const Eigen::MatrixXd J0 = Xe.transpose() * dN;  // dX/dxi (dim x dim)
      const double det = J0.determinant();
      FE2DEM_CHECK(det > 0, "cell " << c << " has det J = " << det
                                    << " at a Gauss point (inverted or badly ordered element)");
      const Eigen::MatrixXd G = dN * J0.inverse();  // dN/dX (nodes x dim)
      std::copy(G.data(), G.data() + nn * dim_, &dNdX_[((c * nq_ + g) * nn) * dim_]);
      wdet_[c * nq_ + g] = ref_->gauss_w[g] * det;
    }
  }
}

VertexCoordinates::VertexCoordinates(DM dm) {
  DM cdm;
  FE2DEM_PETSC(DMGetCoordinateDM(dm, &cdm));
  FE2DEM_PETSC(DMGetCoordinatesLocal(dm, &coords_));
  FE2DEM_PETSC(DMGetLocalSection(cdm, &section_));
  FE2DEM_PETSC(VecGetArrayRead(coords_, &a_));
}

VertexCoordinates::~VertexCoordinates() { VecRestoreArrayRead(coords_, &a_); }

const PetscScalar* VertexCoordinates::operator()(PetscInt vertex) const {
  PetscInt off;
  FE2DEM_PETSC(PetscSectionGetOffset(section_, vertex, &off));
  return a_ + off;
}

PetscInt Solid::global_dof(PetscInt vertex, int comp) const {
  PetscInt goff;
  PetscSectionGetOffset(gsec_, vertex, &goff);
  return goff < 0 ? -1 : goff + comp;
}

void Solid::build_boundaries(const MacroDeck& deck) {
  PetscReal lo[3], hi[3];
  FE2DEM_PETSC(DMGetBoundingBox(dm_, lo, hi));
  double diag = 0;
  for (int i = 0; i < dim_; ++i) diag += (hi[i] - lo[i]) * (hi[i] - lo[i]);
  const double tol = 1e-9 * std::sqrt(diag);
  PetscInt vEnd;
  {
    PetscInt vs;
    FE2DEM_PETSC(DMPlexGetDepthStratum(dm_, 0, &vs, &vEnd));
  }
  const VertexCoordinates coords(dm_);

  released_.assign(specs_.size(), 0);
  boundary_rows_.assign(specs_.size(), {});
  boundary_comps_.assign(specs_.size(), {});
  traction_unit_.assign(specs_.size(), {nullptr, nullptr, nullptr});
  const int nn = ref_->nodes;
  for (std::size_t b = 0; b < specs_.size(); ++b) {
    const BoundarySpec& s = specs_[b];
    // The vertices of this boundary.
    std::vector<char> on(static_cast<std::size_t>(vEnd - vstart_), 0);
    if (s.face_set >= 0) {
      DMLabel label;
      FE2DEM_PETSC(DMGetLabel(dm_, "Face Sets", &label));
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
          FE2DEM_PETSC(DMPlexGetTransitiveClosure(dm_, faces[i], PETSC_TRUE, &ncl, &cl));
          for (PetscInt k = 0; k < ncl; ++k)
            if (cl[2 * k] >= vstart_ && cl[2 * k] < vEnd) on[cl[2 * k] - vstart_] = 1;
          FE2DEM_PETSC(DMPlexRestoreTransitiveClosure(dm_, faces[i], PETSC_TRUE, &ncl, &cl));
        }
        count = n;
        FE2DEM_PETSC(ISRestoreIndices(is, &faces));
        FE2DEM_PETSC(ISDestroy(&is));
      }
      MPI_Allreduce(MPI_IN_PLACE, &count, 1, MPI_LONG, MPI_SUM, comm_);
      if (count == 0)
        FE2DEM_FAIL(deck.file << ": boundary '" << s.name << "': face_set " << s.face_set
                              << " has no faces in " << deck.mesh.file);
    } else {
      for (PetscInt v = vstart_; v < vEnd; ++v) {
        const PetscScalar* xv = coords(v);
        const double x = xv[s.axis];
        bool hit = false;
        switch (s.side) {
          case BoundarySpec::Side::Min: hit = std::abs(x - lo[s.axis]) < tol; break;
          case BoundarySpec::Side::Max: hit = std::abs(x - hi[s.axis]) < tol; break;
          case BoundarySpec::Side::Both:
            hit = std::abs(x - lo[s.axis]) < tol || std::abs(x - hi[s.axis]) < tol;
            break;
          case BoundarySpec::Side::At: hit = std::abs(x - s.at) < tol; break;
        }
        for (int i = 0; i < dim_; ++i)
          if (s.within[i] && (xv[i] < (*s.within[i])[0] - tol || xv[i] > (*s.within[i])[1] + tol))
            hit = false;
        on[v - vstart_] = hit;
      }
    }
    long count = std::count(on.begin(), on.end(), 1);
    MPI_Allreduce(MPI_IN_PLACE, &count, 1, MPI_LONG, MPI_SUM, comm_);
    if (count == 0)
      FE2DEM_FAIL(deck.file << ": boundary '" << s.name
                            << "' selects no node of the mesh (check its 'where')");

    for (PetscInt v = vstart_; v < vEnd; ++v) {
      if (!on[v - vstart_]) continue;
      Vec3 X = Vec3::Zero();
      for (int i = 0; i < dim_; ++i) X[i] = coords(v)[i];
      for (int i = 0; i < dim_; ++i) {
        if (!s.component[i]) continue;
        const PetscInt row = global_dof(v, i);
        if (row < 0) continue;  // owned by another rank
        if (s.kind == BoundarySpec::Kind::Displacement)
          constraint_map_[row] = Constraint{row, static_cast<int>(b), i, X};
        boundary_rows_[b].push_back(row);
        boundary_comps_[b].push_back(i);
      }
    }
    if (s.kind == BoundarySpec::Kind::Displacement) continue;
    // Traction: unit nodal loads of each component from the cell faces on the boundary
    // (a face is on it when all its nodes are), integrated on the reference configuration.
    for (int i = 0; i < dim_; ++i) {
      if (!s.component[i]) continue;
      FE2DEM_PETSC(VecDuplicate(X_, &traction_unit_[b][i]));
      FE2DEM_PETSC(VecSet(traction_unit_[b][i], 0));
    }
    Eigen::VectorXd N;
    Eigen::MatrixXd dN;
    const double g = 1 / std::sqrt(3.0);
    for (int c = 0; c < ncells_; ++c) {
      Eigen::MatrixXd Xe(nn, dim_);
      for (int a = 0; a < nn; ++a) {
        const PetscScalar* x = coords(cell_vertices_[c * nn + a]);
        for (int i = 0; i < dim_; ++i) Xe(a, i) = x[i];
      }
      for (int k = 0; k < dim_; ++k)
        for (const double side : {-1.0, 1.0}) {
          bool all = true;
          for (int a = 0; a < nn && all; ++a)
            if (ref_->node_xi[a][k] == side && !on[cell_vertices_[c * nn + a] - vstart_]) all = false;
          if (!all) continue;
          // Gauss points on the face xi_k = side.
          std::vector<Eigen::Vector3d> pts;
          const int o1 = (k + 1) % dim_, o2 = (k + 2) % dim_;
          for (double u : {-g, g})
            for (double w : (dim_ == 3 ? std::vector<double>{-g, g} : std::vector<double>{0.0})) {
              Eigen::Vector3d xi = Eigen::Vector3d::Zero();
              xi[k] = side;
              xi[o1] = u;
              if (dim_ == 3) xi[o2] = w;
              pts.push_back(xi);
            }
          std::vector<double> fe(static_cast<std::size_t>(nn), 0.0);
          for (const auto& xi : pts) {
            ref_->shape(xi, N, dN);
            const Eigen::MatrixXd T = Xe.transpose() * dN;  // columns dX/dxi_j
            double dA;
            if (dim_ == 3) {
              const Eigen::Vector3d t1 = T.col(o1), t2 = T.col(o2);
              dA = t1.cross(t2).norm();
            } else {
              dA = T.col(o1).norm();
            }
            for (int a = 0; a < nn; ++a) fe[a] += N[a] * dA;
          }
          for (int i = 0; i < dim_; ++i) {
            if (!traction_unit_[b][i]) continue;
            for (int a = 0; a < nn; ++a) {
              if (fe[a] == 0) continue;
              FE2DEM_PETSC(VecSetValue(traction_unit_[b][i], cell_gdof_[c * nn + a] + i, fe[a], ADD_VALUES));
            }
          }
        }
    }
    for (int i = 0; i < dim_; ++i) {
      if (!traction_unit_[b][i]) continue;
      FE2DEM_PETSC(VecAssemblyBegin(traction_unit_[b][i]));
      FE2DEM_PETSC(VecAssemblyEnd(traction_unit_[b][i]));
    }
  }
  rebuild_constraints();
}

void Solid::release(std::size_t b) {
  released_[b] = 1;
  released_this_step_ = true;
  dt_last_ = 0;  // the step is solved again without the predictor
  rebuild_constraints();
}

void Solid::rebuild_constraints() {
  constraints_.clear();
  for (const auto& [row, c] : constraint_map_)
    if (!released_[c.boundary]) constraints_.push_back(c);
  cache_ok_ = false;
}

bool Solid::pulls(std::size_t b, const Vec3& reaction) const {
  const BoundarySpec& s = specs_[b];
  if (!s.unilateral || released_[b]) return false;
  // The internal force on the boundary's nodes points into the body while the body pushes
  // on the platen; along the outward normal it means the body pulls.
  const double outward = s.side == BoundarySpec::Side::Max ? 1.0 : -1.0;
  return outward * reaction[s.axis] > 0;
}

std::vector<std::pair<Vec3, Vec3>> Solid::nodal_displacements() const {
  std::vector<std::pair<Vec3, Vec3>> out;
  const VertexCoordinates coords(dm_);
  const PetscScalar* xa;
  FE2DEM_PETSC(VecGetArrayRead(X_, &xa));
  PetscInt vs, ve;
  FE2DEM_PETSC(DMPlexGetDepthStratum(dm_, 0, &vs, &ve));
  for (PetscInt v = vs; v < ve; ++v) {
    const PetscInt g = global_dof(v, 0);
    if (g < 0) continue;
    Vec3 X = Vec3::Zero(), u = Vec3::Zero();
    for (int i = 0; i < dim_; ++i) {
      X[i] = coords(v)[i];
      u[i] = xa[g - rstart_ + i];
    }
    out.emplace_back(X, u);
  }
  FE2DEM_PETSC(VecRestoreArrayRead(X_, &xa));
  return out;
}

Vec3 Solid::boundary_displacement(std::size_t b) const {
  double loc[6] = {}, glob[6];
  const PetscScalar* xa;
  FE2DEM_PETSC(VecGetArrayRead(X_, &xa));
  for (std::size_t j = 0; j < boundary_rows_[b].size(); ++j) {
    loc[boundary_comps_[b][j]] += xa[boundary_rows_[b][j] - rstart_];
    loc[3 + boundary_comps_[b][j]] += 1;
  }
  FE2DEM_PETSC(VecRestoreArrayRead(X_, &xa));
  MPI_Allreduce(loc, glob, 6, MPI_DOUBLE, MPI_SUM, comm_);
  Vec3 u = Vec3::Zero();
  for (int i = 0; i < 3; ++i)
    if (glob[3 + i] > 0) u[i] = glob[i] / glob[3 + i];
  return u;
}

void Solid::configure_solver(const std::string& options) {
  FE2DEM_PETSC(SNESCreate(comm_, &snes_));
  FE2DEM_PETSC(SNESSetFunction(snes_, R_, form_function, this));
  FE2DEM_PETSC(SNESSetJacobian(snes_, J_, J_, form_jacobian, this));
  KSP ksp;
  PC pc;
  FE2DEM_PETSC(SNESGetKSP(snes_, &ksp));
  FE2DEM_PETSC(KSPGetPC(ksp, &pc));
  std::string defaults;
  if (global_dofs_ <= 2000) {
    // Direct (MUMPS) for small problems. Above ~2000 dofs GAMG is faster (1.2 s against
    // 3.3 s for two steps on 1e3 hexahedra, Debian's reference BLAS under MUMPS).
    FE2DEM_PETSC(KSPSetType(ksp, KSPPREONLY));
    FE2DEM_PETSC(PCSetType(pc, PCLU));
    FE2DEM_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  } else {
    // GMRES with smoothed-aggregation AMG on the rigid-body near-null space, the levels
    // smoothed by 3 GMRES iterations on Jacobi. The plastic tangent is not symmetric and
    // dP/dF of a stressed body is indefinite in rotation: CG and GAMG's default Chebyshev
    // smoother (which assume SPD) stall - 11 cut-backs in 24 steps and ~230 Krylov
    // iterations per solve on 1e4 hexahedra, against none and ~14 - and SOR breaks down on
    // the zero diagonals GAMG's coarse operators get from the constrained rows (1e5 cells).
    FE2DEM_PETSC(KSPSetType(ksp, KSPGMRES));
    FE2DEM_PETSC(KSPGMRESSetRestart(ksp, 100));
    FE2DEM_PETSC(PCSetType(pc, PCGAMG));
    defaults = "-mg_levels_ksp_type gmres -mg_levels_ksp_max_it 3 -mg_levels_pc_type jacobi ";
    FE2DEM_PETSC(KSPSetTolerances(ksp, 1e-8, PETSC_DEFAULT, PETSC_DEFAULT, 1000));
    Vec xyz;
    FE2DEM_PETSC(VecDuplicate(X_, &xyz));
    const VertexCoordinates coords(dm_);
    PetscScalar* xa;
    FE2DEM_PETSC(VecGetArray(xyz, &xa));
    PetscInt vs, ve;
    FE2DEM_PETSC(DMPlexGetDepthStratum(dm_, 0, &vs, &ve));
    for (PetscInt v = vs; v < ve; ++v) {
      const PetscInt g = global_dof(v, 0);
      if (g < 0) continue;
      for (int i = 0; i < dim_; ++i) xa[g - rstart_ + i] = coords(v)[i];
    }
    FE2DEM_PETSC(VecRestoreArray(xyz, &xa));
      FE2DEM_PETSC(VecSetBlockSize(xyz, dim_));
    MatNullSpace ns;
    FE2DEM_PETSC(MatNullSpaceCreateRigidBody(xyz, &ns));
    FE2DEM_PETSC(MatSetNearNullSpace(J_, ns));
    FE2DEM_PETSC(MatNullSpaceDestroy(&ns));
    FE2DEM_PETSC(VecDestroy(&xyz));
  }
  // Defaults: ||R|| below 1e-13 E L^(dim-1) or 1e-10 of the step's initial residual;
  // -snes_atol, -snes_rtol, ... in the options override them.
  FE2DEM_PETSC(SNESSetTolerances(snes_, 1e-13 * force_scale_, 1e-10, 1e-14, max_iterations_, -1));
  FE2DEM_PETSC(SNESSetConvergenceTest(snes_, converged, this, nullptr));
  // Our defaults first, so that the deck's and the command line's options override them.
  FE2DEM_PETSC(PetscOptionsInsertString(nullptr, (defaults + options).c_str()));
  FE2DEM_PETSC(SNESSetFromOptions(snes_));
  history_.assign(1001, 0.0);
  FE2DEM_PETSC(SNESSetConvergenceHistory(snes_, history_.data(), nullptr, 1000, PETSC_TRUE));
}

std::string Solid::linear_solver() const {
  KSP ksp;
  PC pc;
  KSPType kt;
  PCType pt;
  MatSolverType st = nullptr;
  FE2DEM_PETSC(SNESGetKSP(snes_, &ksp));
  FE2DEM_PETSC(KSPGetPC(ksp, &pc));
  FE2DEM_PETSC(KSPGetType(ksp, &kt));
  FE2DEM_PETSC(PCGetType(pc, &pt));
  std::string s = std::string(kt) + " + " + pt;
  if (std::string(pt) == PCLU || std::string(pt) == PCCHOLESKY) {
    FE2DEM_PETSC(PCFactorGetMatSolverType(pc, &st));
    if (st) s += std::string(" (") + st + ")";
  }
  return s;
}

bool Solid::evaluate(Vec X) {
  PetscObjectState st;
  PetscObjectStateGet(reinterpret_cast<PetscObject>(X), &st);
  if (cache_ok_ && X == cached_vec_ && st == cached_state_) return true;
  const auto t0 = std::chrono::steady_clock::now();
  FE2DEM_PETSC(DMGlobalToLocalBegin(dm_, X, INSERT_VALUES, Xloc_));
  FE2DEM_PETSC(DMGlobalToLocalEnd(dm_, X, INSERT_VALUES, Xloc_));
  const PetscScalar* u;
  FE2DEM_PETSC(VecGetArrayRead(Xloc_, &u));
  const int nn = ref_->nodes;
  bool ok = true;
  for (int c = 0; c < ncells_ && ok; ++c)
    for (int g = 0; g < nq_; ++g) {
      const double* G = &dNdX_[((c * nq_ + g) * nn) * dim_];  // column-major nodes x dim
      Mat3 F = Mat3::Identity();
      for (int a = 0; a < nn; ++a) {
        const PetscScalar* ua = u + cell_ldof_[c * nn + a];
        for (int i = 0; i < dim_; ++i)
          for (int J = 0; J < dim_; ++J) F(i, J) += ua[i] * G[J * nn + a];
      }
      const std::size_t k = static_cast<std::size_t>(c * nq_ + g);
      F_[k] = F;
      try {
        resp_[k] = mp_[k]->trial(F, dt_);
      } catch (const Error& e) {
        last_error_ = e.what();
        ok = false;
        break;
      }
    }
  FE2DEM_PETSC(VecRestoreArrayRead(Xloc_, &u));
  // This rank's own trials, before it waits for the others (the load balance).
  t_material_ += seconds_since(t0);
  int lok = ok ? 1 : 0, gok = 0;
  MPI_Allreduce(&lok, &gok, 1, MPI_INT, MPI_MIN, comm_);
  ++n_residuals_;
  cache_ok_ = gok == 1;
  cached_vec_ = X;
  cached_state_ = st;
  return cache_ok_;
}

double Solid::assemble_force(Vec f) const {
  const int nn = ref_->nodes;
  double flux = 0;
  FE2DEM_PETSC(VecSet(f, 0));
  std::vector<PetscInt> idx(static_cast<std::size_t>(nn * dim_));
  std::vector<PetscScalar> fe(idx.size());
  for (int c = 0; c < ncells_; ++c) {
    std::fill(fe.begin(), fe.end(), 0.0);
    for (int g = 0; g < nq_; ++g) {
      const std::size_t k = static_cast<std::size_t>(c * nq_ + g);
      const double* G = &dNdX_[((c * nq_ + g) * nn) * dim_];
      const Mat3& P = resp_[k].P;
      const double w = wdet_[k];
      for (int a = 0; a < nn; ++a)
        for (int i = 0; i < dim_; ++i) {
          double s = 0;
          for (int J = 0; J < dim_; ++J) s += P(i, J) * G[J * nn + a];
          fe[a * dim_ + i] += s * w;
        }
    }
    for (int a = 0; a < nn; ++a)
      for (int i = 0; i < dim_; ++i) idx[a * dim_ + i] = cell_gdof_[c * nn + a] + i;
    for (double v : fe) flux += v * v;
    FE2DEM_PETSC(VecSetValues(f, nn * dim_, idx.data(), fe.data(), ADD_VALUES));
  }
  FE2DEM_PETSC(VecAssemblyBegin(f));
  FE2DEM_PETSC(VecAssemblyEnd(f));
  return flux;
}

void Solid::assemble_jacobian(Mat A) const {
  const int nn = ref_->nodes, nd = nn * dim_;
  FE2DEM_PETSC(MatZeroEntries(A));
  std::vector<PetscInt> idx(static_cast<std::size_t>(nd));
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Ke(nd, nd);
  for (int c = 0; c < ncells_; ++c) {
    Ke.setZero();
    for (int g = 0; g < nq_; ++g) {
      const std::size_t k = static_cast<std::size_t>(c * nq_ + g);
      const double* G = &dNdX_[((c * nq_ + g) * nn) * dim_];
      const Mat9& D = resp_[k].dPdF;
      const double w = wdet_[k];
      // B_a(i, J) = dN_a/dX_J; K_(a i),(b k) = sum_JL B_a,J D(iJ, kL) B_b,L w
      for (int a = 0; a < nn; ++a)
        for (int i = 0; i < dim_; ++i) {
          double t[3][3] = {};  // t[k][L] = sum_J G_aJ D(iJ,kL)
          for (int J = 0; J < dim_; ++J) {
            const double gaJ = G[J * nn + a];
            for (int kk = 0; kk < dim_; ++kk)
              for (int L = 0; L < dim_; ++L) t[kk][L] += gaJ * D(voigt9(i, J), voigt9(kk, L));
          }
          for (int b = 0; b < nn; ++b)
            for (int kk = 0; kk < dim_; ++kk) {
              double s = 0;
              for (int L = 0; L < dim_; ++L) s += t[kk][L] * G[L * nn + b];
              Ke(a * dim_ + i, b * dim_ + kk) += s * w;
            }
        }
    }
    for (int a = 0; a < nn; ++a)
      for (int i = 0; i < dim_; ++i) idx[a * dim_ + i] = cell_gdof_[c * nn + a] + i;
    FE2DEM_PETSC(MatSetValues(A, nd, idx.data(), nd, idx.data(), Ke.data(), ADD_VALUES));
  }
  FE2DEM_PETSC(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
  FE2DEM_PETSC(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  std::vector<PetscInt> rows;
  rows.reserve(constraints_.size());
  for (const Constraint& c : constraints_) rows.push_back(c.row);
  FE2DEM_PETSC(MatZeroRowsColumns(A, static_cast<PetscInt>(rows.size()), rows.data(), bc_scale_,
                                  nullptr, nullptr));
}

// PETSc's tests (atol, rtol, stol, divergence), and, for a material whose stress is known
// only to a relative accuracy (a DEM RVE's hold tolerance), ||R|| <= force_tolerance times
// the norm of the element force vectors - the forces that flow through the nodes, which
// do not cancel at equilibrium as the assembled internal forces do (Abaqus' criterion
// compares the residual with a time-averaged element force in the same spirit).
PetscErrorCode Solid::converged(SNES snes, PetscInt it, PetscReal xnorm, PetscReal snorm,
                                PetscReal fnorm, SNESConvergedReason* reason, void* ctx) {
  PetscCall(SNESConvergedDefault(snes, it, xnorm, snorm, fnorm, reason, nullptr));
  const auto* s = static_cast<const Solid*>(ctx);
  if (*reason == SNES_CONVERGED_ITERATING && s->force_tolerance_ > 0 &&
      fnorm <= s->force_tolerance_ * s->force_flux_)
    *reason = SNES_CONVERGED_FNORM_ABS;
  return 0;
}

PetscErrorCode Solid::form_function(SNES snes, Vec x, Vec f, void* ctx) {
  auto* s = static_cast<Solid*>(ctx);
  try {
    if (!s->evaluate(x)) {
      PetscCall(SNESSetFunctionDomainError(snes));
      PetscCall(VecSet(f, NAN));
      return 0;
    }
    const auto t0 = std::chrono::steady_clock::now();
    double flux = s->assemble_force(f);
    MPI_Allreduce(MPI_IN_PLACE, &flux, 1, MPI_DOUBLE, MPI_SUM, s->comm_);
    s->force_flux_ = std::sqrt(flux);
    PetscCall(VecAXPY(f, -1.0, s->fext_));
    // Constrained rows: u_i - u_i(t).
    PetscScalar* fa;
    const PetscScalar* xa;
    PetscCall(VecGetArray(f, &fa));
    PetscCall(VecGetArrayRead(x, &xa));
    for (const Constraint& c : s->constraints_) {
      const PetscInt i = c.row - s->rstart_;
      fa[i] = s->bc_scale_ * (xa[i] - s->specs_[c.boundary].value(c.comp, c.X, s->time_));
    }
    PetscCall(VecRestoreArrayRead(x, &xa));
    PetscCall(VecRestoreArray(f, &fa));
    s->t_assembly_ += seconds_since(t0);
  } catch (const std::exception& e) {
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "%s", e.what());
  }
  return 0;
}

PetscErrorCode Solid::form_jacobian(SNES snes, Vec x, Mat A, Mat, void* ctx) {
  auto* s = static_cast<Solid*>(ctx);
  try {
    if (!s->evaluate(x)) {
      PetscCall(SNESSetJacobianDomainError(snes));
      return 0;
    }
    const auto t0 = std::chrono::steady_clock::now();
    s->assemble_jacobian(A);
    ++s->n_jacobians_;
    s->t_assembly_ += seconds_since(t0);
  } catch (const std::exception& e) {
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "%s", e.what());
  }
  return 0;
}

void Solid::set_boundary_values(Vec X, double t) const {
  PetscScalar* xa;
  FE2DEM_PETSC(VecGetArray(X, &xa));
  for (const Constraint& c : constraints_)
    xa[c.row - rstart_] = specs_[c.boundary].value(c.comp, c.X, t);
  FE2DEM_PETSC(VecRestoreArray(X, &xa));
}

void Solid::set_max_iterations(int n) {
  max_iterations_ = n;
  FE2DEM_PETSC(SNESSetTolerances(snes_, PETSC_DEFAULT, PETSC_DEFAULT, PETSC_DEFAULT, n, PETSC_DEFAULT));
}

Solid::StepResult Solid::solve(double t, double dt) {
  time_ = t;
  dt_ = dt;
  cache_ok_ = false;
  FE2DEM_PETSC(VecCopy(Xn_, X_));
  if (dt_last_ > 0) {
    FE2DEM_PETSC(VecAXPY(X_, dt / dt_last_, Xn_));
    FE2DEM_PETSC(VecAXPY(X_, -dt / dt_last_, Xprev_));
  }
  set_boundary_values(X_, t);
  FE2DEM_PETSC(VecSet(fext_, 0));
  for (std::size_t b = 0; b < specs_.size(); ++b)
    for (int i = 0; i < dim_; ++i)
      if (traction_unit_[b][i])
        FE2DEM_PETSC(VecAXPY(fext_, specs_[b].component[i]->at(t), traction_unit_[b][i]));
  const auto t0 = std::chrono::steady_clock::now();
  FE2DEM_PETSC(SNESSolve(snes_, nullptr, X_));
  t_solve_ += seconds_since(t0);
  PetscInt lits;
  FE2DEM_PETSC(SNESGetLinearSolveIterations(snes_, &lits));
  n_linear_ += lits;
  SNESConvergedReason reason;
  FE2DEM_PETSC(SNESGetConvergedReason(snes_, &reason));
  StepResult r;
  r.converged = reason > 0;
  r.reason = SNESConvergedReasons[reason];
  if (reason == SNES_DIVERGED_FUNCTION_DOMAIN && !last_error_.empty())
    r.reason += " (" + last_error_ + ")";
  last_error_.clear();
  PetscInt its, nh;
  FE2DEM_PETSC(SNESGetIterationNumber(snes_, &its));
  r.iterations = static_cast<int>(its);
  PetscReal* h;
  FE2DEM_PETSC(SNESGetConvergenceHistory(snes_, &h, nullptr, &nh));
  r.residual_norms.assign(h, h + nh);
  if (r.converged) r.converged = evaluate(X_);  // the accepted state's trials, for commit()
  return r;
}

void Solid::accept() {
  FE2DEM_CHECK(cache_ok_, "accept() without a converged solve");
  for (auto& m : mp_) m->commit();
  // After a release the last increment is the body's recovery, not a trend to follow (a
  // cohesionless material extrapolated into tension has no unique state): no predictor
  // from it.
  FE2DEM_PETSC(VecCopy(released_this_step_ ? X_ : Xn_, Xprev_));
  FE2DEM_PETSC(VecCopy(X_, Xn_));
  dt_last_ = dt_;
  released_this_step_ = false;
}

void Solid::reject() {
  FE2DEM_PETSC(VecCopy(Xn_, X_));
  cache_ok_ = false;
}

Solid::Averages Solid::averages() const {
  double loc[12] = {};  // P F^T w (9), J w, w, kappa w
  for (std::size_t k = 0; k < resp_.size(); ++k) {
    const double w = wdet_[k];
    const Mat3 tau = resp_[k].P * F_[k].transpose();
    for (int i = 0; i < 9; ++i) loc[i] += tau(i / 3, i % 3) * w;
    loc[9] += F_[k].determinant() * w;
    loc[10] += w;
    loc[11] += resp_[k].plastic_volumetric_strain * w;
  }
  double glob[12];
  MPI_Allreduce(loc, glob, 12, MPI_DOUBLE, MPI_SUM, comm_);
  Averages a;
  for (int i = 0; i < 9; ++i) a.sigma(i / 3, i % 3) = glob[i] / glob[9];
  a.volume = glob[9];
  a.volume0 = glob[10];
  a.plastic_volumetric_strain = glob[11] / glob[10];
  return a;
}

std::vector<Vec3> Solid::reactions() {
  std::vector<Vec3> out(specs_.size(), Vec3::Zero());
  FE2DEM_CHECK(cache_ok_, "reactions() needs an evaluated state");
  assemble_force(R_);
  const PetscScalar* fa;
  FE2DEM_PETSC(VecGetArrayRead(R_, &fa));
  std::vector<double> loc(3 * specs_.size(), 0.0), glob(loc.size());
  for (std::size_t b = 0; b < specs_.size(); ++b)
    for (std::size_t j = 0; j < boundary_rows_[b].size(); ++j)
      loc[3 * b + boundary_comps_[b][j]] += fa[boundary_rows_[b][j] - rstart_];
  FE2DEM_PETSC(VecRestoreArrayRead(R_, &fa));
  MPI_Allreduce(loc.data(), glob.data(), static_cast<int>(loc.size()), MPI_DOUBLE, MPI_SUM, comm_);
  for (std::size_t b = 0; b < specs_.size(); ++b)
    out[b] = Vec3(glob[3 * b], glob[3 * b + 1], glob[3 * b + 2]);
  return out;
}

Vec3 Solid::boundary_value(std::size_t b, double t) const {
  Vec3 v = Vec3::Zero();
  for (int i = 0; i < dim_; ++i)
    if (specs_[b].component[i]) v[i] = specs_[b].component[i]->at(t);
  return v;
}

void Solid::save_state(H5Group* g) const {
  int size;
  MPI_Comm_size(comm_, &size);
  // Displacements (committed and the one before, for the predictor) in PETSc's order.
  VecScatter sc;
  Vec X0;
  FE2DEM_PETSC(VecScatterCreateToZero(Xn_, &sc, &X0));
  for (const auto& [name, v] : {std::pair{"displacement", Xn_}, std::pair{"previous_displacement", Xprev_}}) {
    FE2DEM_PETSC(VecScatterBegin(sc, v, X0, INSERT_VALUES, SCATTER_FORWARD));
    FE2DEM_PETSC(VecScatterEnd(sc, v, X0, INSERT_VALUES, SCATTER_FORWARD));
    if (!g) continue;
    PetscInt n;
    const PetscScalar* a;
    FE2DEM_PETSC(VecGetLocalSize(X0, &n));
    FE2DEM_PETSC(VecGetArrayRead(X0, &a));
    g->write(name, std::vector<double>(a, a + n));
    FE2DEM_PETSC(VecRestoreArrayRead(X0, &a));
  }
  if (g) {
    g->write_scalar("last_dt", dt_last_);
    g->write_scalar("ranks", std::int64_t(size));
    g->write_scalar("cells", std::int64_t(global_cells_));
    std::vector<std::int64_t> rel(released_.begin(), released_.end());
    g->write("released", rel);
  }
  FE2DEM_PETSC(VecScatterDestroy(&sc));
  FE2DEM_PETSC(VecDestroy(&X0));
  // Material points, packed one after the other (their sizes may differ), in rank order.
  std::vector<double> st;
  for (const auto& m : mp_) m->pack(st);
  std::vector<std::int64_t> counts;
  const std::vector<double> all = gather(st, comm_, &counts);
  if (g) {
    g->write("material_state", all);
    g->write("material_counts", counts);
  }
}

void Solid::load_state(const H5Group* g) {
  int size, rank;
  MPI_Comm_size(comm_, &size);
  MPI_Comm_rank(comm_, &rank);
  std::int64_t meta[2] = {0, 0};
  if (g) {
    meta[0] = g->read_int("ranks");
    meta[1] = g->read_int("cells");
  }
  MPI_Bcast(meta, 2, MPI_INT64_T, 0, comm_);
  FE2DEM_CHECK(meta[0] == size, "the checkpoint was written by " << meta[0] << " ranks; restart it on "
                                                                 << meta[0] << " (mpirun -np " << meta[0] << ")");
  FE2DEM_CHECK(meta[1] == global_cells_, "the checkpoint has " << meta[1] << " cells, the deck's mesh "
                                                               << global_cells_);
  VecScatter sc;
  Vec X0;
  FE2DEM_PETSC(VecScatterCreateToZero(Xn_, &sc, &X0));
  for (const auto& [name, v] : {std::pair{"displacement", Xn_}, std::pair{"previous_displacement", Xprev_}}) {
    if (g) {
      const std::vector<double> u = g->read_doubles(name);
      PetscInt n;
      FE2DEM_PETSC(VecGetLocalSize(X0, &n));
      FE2DEM_CHECK(PetscInt(u.size()) == n, "checkpoint " << name << " has " << u.size() << " values, expected " << n);
      PetscScalar* a;
      FE2DEM_PETSC(VecGetArray(X0, &a));
      std::copy(u.begin(), u.end(), a);
      FE2DEM_PETSC(VecRestoreArray(X0, &a));
    }
    FE2DEM_PETSC(VecScatterBegin(sc, X0, v, INSERT_VALUES, SCATTER_REVERSE));
    FE2DEM_PETSC(VecScatterEnd(sc, X0, v, INSERT_VALUES, SCATTER_REVERSE));
  }
  double last_dt = g ? g->read_double("last_dt") : 0.0;
  MPI_Bcast(&last_dt, 1, MPI_DOUBLE, 0, comm_);
  dt_last_ = last_dt;
  FE2DEM_PETSC(VecScatterDestroy(&sc));
  FE2DEM_PETSC(VecDestroy(&X0));
  FE2DEM_PETSC(VecCopy(Xn_, X_));
  std::vector<std::int64_t> rel(released_.size(), 0);
  if (g) rel = g->read_ints("released");
  FE2DEM_CHECK(rel.size() == released_.size(), "checkpoint has " << rel.size() << " boundaries, the deck "
                                                                 << released_.size());
  MPI_Bcast(rel.data(), static_cast<int>(rel.size()), MPI_INT64_T, 0, comm_);
  for (std::size_t b = 0; b < rel.size(); ++b) released_[b] = rel[b] != 0;
  rebuild_constraints();
  std::vector<double> all;
  std::vector<std::int64_t> counts;
  if (g) {
    all = g->read_doubles("material_state");
    counts = g->read_ints("material_counts");
  }
  const std::vector<double> st = scatter(all, counts, comm_);
  const double* in = st.data();
  const double* end = st.data() + st.size();
  for (auto& m : mp_) in = m->unpack(in, end);
  FE2DEM_CHECK(in == end, "checkpoint material state has " << st.size() << " values on this rank, "
                              << (end - in) << " more than its " << mp_.size() << " material points read");
  cache_ok_ = false;
}

Solid::CellFields Solid::cell_fields() const {
  CellFields f;
  for (int c = 0; c < ncells_; ++c) {
    Mat3 sig = Mat3::Zero();
    double vol = 0, vol0 = 0, kap = 0;
    for (int g = 0; g < nq_; ++g) {
      const std::size_t k = static_cast<std::size_t>(c * nq_ + g);
      sig += resp_[k].P * F_[k].transpose() * wdet_[k];
      vol += F_[k].determinant() * wdet_[k];
      vol0 += wdet_[k];
      kap += resp_[k].plastic_volumetric_strain * wdet_[k];
    }
    sig /= vol;
    for (const auto& [i, j] : {std::pair{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}})
      f.sigma.push_back(sig(i, j));
    f.p.push_back(-sig.trace() / 3);
    const Mat3 d = sig - sig.trace() / 3 * Mat3::Identity();
    f.q.push_back(std::sqrt(1.5 * (d.array() * d.array()).sum()));
    f.eps_vol.push_back(1 - vol / vol0);
    f.eps_vol_plastic.push_back(kap / vol0);
  }
  return f;
}

}  // namespace fe2dem
