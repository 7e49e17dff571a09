// SPDX-License-Identifier: MIT
#include "macro/fe/mesh.h"

#include <algorithm>
#include <cmath>

#include "base/error.h"
#include "macro/fe/petsc_check.h"

namespace fe2dem {

namespace {

/// Global index of a dof from a global-section offset (ghosts are stored as -(off+1)).
PetscInt decode(PetscInt off) { return off >= 0 ? off : -(off + 1); }

}  // namespace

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

FeMesh::FeMesh(const MeshSpec& spec, const std::string& deck_file, MPI_Comm comm)
    : comm_(comm), dim_(spec.dim) {
  create(spec, deck_file);
  ref_ = &ReferenceElement::get(dim_);
  nq_ = static_cast<int>(ref_->gauss_w.size());
  number_dofs();
  reference_geometry();
}

FeMesh::~FeMesh() { DMDestroy(&dm_); }

double FeMesh::size() const {
  double L = 0;
  for (int i = 0; i < dim_; ++i) L = std::max(L, hi_[i] - lo_[i]);
  return L;
}

PetscInt FeMesh::global_dof(PetscInt vertex, int comp) const {
  PetscInt goff;
  FE2DEM_PETSC(PetscSectionGetOffset(gsec_, vertex, &goff));
  return goff < 0 ? -1 : goff + comp;
}

void FeMesh::create(const MeshSpec& ms, const std::string& deck_file) {
  DM dm = nullptr;
  if (ms.kind == "gmsh") {
    FE2DEM_PETSC(DMPlexCreateFromFile(comm_, ms.file.c_str(), "fe2dem", PETSC_TRUE, &dm));
    PetscInt d;
    FE2DEM_PETSC(DMGetDimension(dm, &d));
    if (d != dim_) {
      DMDestroy(&dm);
      FE2DEM_FAIL(deck_file << ": mesh.gmsh.dim is " << dim_ << " but " << ms.file << " is a " << d
                            << "D mesh");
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
  PetscReal lo[3], hi[3];
  FE2DEM_PETSC(DMGetBoundingBox(dm_, lo, hi));
  for (int i = 0; i < dim_; ++i) {
    lo_[i] = lo[i];
    hi_[i] = hi[i];
  }
}

void FeMesh::number_dofs() {
  // One displacement vector of dim components on every vertex.
  PetscInt pStart, pEnd, cEnd;
  FE2DEM_PETSC(DMPlexGetChart(dm_, &pStart, &pEnd));
  FE2DEM_PETSC(DMPlexGetDepthStratum(dm_, 0, &vstart_, &vend_));
  FE2DEM_PETSC(DMPlexGetHeightStratum(dm_, 0, &cstart_, &cEnd));
  PetscSection s;
  FE2DEM_PETSC(PetscSectionCreate(comm_, &s));
  FE2DEM_PETSC(PetscSectionSetChart(s, pStart, pEnd));
  for (PetscInt v = vstart_; v < vend_; ++v) FE2DEM_PETSC(PetscSectionSetDof(s, v, dim_));
  FE2DEM_PETSC(PetscSectionSetUp(s));
  FE2DEM_PETSC(DMSetLocalSection(dm_, s));
  FE2DEM_PETSC(PetscSectionDestroy(&s));
  FE2DEM_PETSC(DMGetLocalSection(dm_, &lsec_));
  FE2DEM_PETSC(DMGetGlobalSection(dm_, &gsec_));
  FE2DEM_PETSC(DMSetMatType(dm_, MATAIJ));
  Vec x;
  PetscInt rend, nglob;
  FE2DEM_PETSC(DMGetGlobalVector(dm_, &x));
  FE2DEM_PETSC(VecGetOwnershipRange(x, &rstart_, &rend));
  FE2DEM_PETSC(VecGetSize(x, &nglob));
  FE2DEM_PETSC(DMRestoreGlobalVector(dm_, &x));
  global_dofs_ = nglob;
  ncells_ = static_cast<int>(cEnd - cstart_);
  long nc = ncells_;
  MPI_Allreduce(MPI_IN_PLACE, &nc, 1, MPI_LONG, MPI_SUM, comm_);
  global_cells_ = nc;
}

void FeMesh::reference_geometry() {
  const int nn = ref_->nodes;
  cell_vertices_.resize(static_cast<std::size_t>(ncells_ * nn));
  cell_ldof_.resize(cell_vertices_.size());
  cell_gdof_.resize(cell_vertices_.size());
  dNdX_.resize(static_cast<std::size_t>(ncells_ * nq_ * nn * dim_));
  dNdX0_.resize(static_cast<std::size_t>(ncells_ * nn * dim_));
  wdet_.resize(static_cast<std::size_t>(ncells_ * nq_));
  const VertexCoordinates coords(dm_);
  Eigen::VectorXd N;
  Eigen::MatrixXd dN;
  for (int c = 0; c < ncells_; ++c) {
    PetscInt* closure = nullptr;
    PetscInt ncl;
    FE2DEM_PETSC(DMPlexGetTransitiveClosure(dm_, cstart_ + c, PETSC_TRUE, &ncl, &closure));
    int a = 0;
    for (PetscInt k = 0; k < ncl; ++k) {
      const PetscInt p = closure[2 * k];
      if (p < vstart_ || p >= vend_) continue;
      FE2DEM_CHECK(a < nn, "cell " << c << " has more than " << nn << " vertices");
      cell_vertices_[c * nn + a] = p;
      PetscInt off, goff;
      FE2DEM_PETSC(PetscSectionGetOffset(lsec_, p, &off));
      FE2DEM_PETSC(PetscSectionGetOffset(gsec_, p, &goff));
      cell_ldof_[c * nn + a] = off;
      cell_gdof_[c * nn + a] = decode(goff);
      ++a;
    }
    FE2DEM_PETSC(DMPlexRestoreTransitiveClosure(dm_, cstart_ + c, PETSC_TRUE, &ncl, &closure));
    FE2DEM_CHECK(a == nn, "cell " << c << " has " << a << " vertices; the solver takes "
                                  << (dim_ == 3 ? "hexahedra (8)" : "quadrilaterals (4)"));
    Eigen::MatrixXd Xe(nn, dim_);
    for (int b = 0; b < nn; ++b) {
      const PetscScalar* x = coords(cell_vertices_[c * nn + b]);
      for (int i = 0; i < dim_; ++i) Xe(b, i) = x[i];
    }
    double det = 0;
    // dN/dX (nodes x dim) at natural coordinates xi, and det(dX/dxi) in `det`.
    const auto gradients = [&](const Eigen::Vector3d& xi, const char* where) {
      ref_->shape(xi, N, dN);
      const Eigen::MatrixXd J0 = Xe.transpose() * dN;  // dX/dxi (dim x dim)
      det = J0.determinant();
      FE2DEM_CHECK(det > 0, "cell " << c << " has det J = " << det << " at " << where
                                    << " (inverted or badly ordered element)");
      return Eigen::MatrixXd(dN * J0.inverse());
    };
    for (int g = 0; g < nq_; ++g) {
      const Eigen::MatrixXd G = gradients(ref_->gauss_xi[g], "a Gauss point");
      std::copy(G.data(), G.data() + nn * dim_, &dNdX_[((c * nq_ + g) * nn) * dim_]);
      wdet_[c * nq_ + g] = ref_->gauss_w[g] * det;
    }
    const Eigen::MatrixXd G0 = gradients(Eigen::Vector3d::Zero(), "its centre");
    std::copy(G0.data(), G0.data() + nn * dim_, &dNdX0_[c * nn * dim_]);
  }
}

}  // namespace fe2dem
