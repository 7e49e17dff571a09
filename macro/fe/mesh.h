// SPDX-License-Identifier: MIT
#pragma once
// The distributed mesh of the solid: a DMPlex (box, graded layer or Gmsh file) with one
// displacement vector on every vertex, the local cells' connectivity and their reference
// geometry at the Gauss points and cell centres (dN/dX, weight * det J0).
#include <petscdmplex.h>

#include <string>
#include <vector>

#include "base/types.h"
#include "macro/fe/deck.h"
#include "macro/fe/element.h"

namespace fe2dem {

/// Read access to the local vertex coordinates of a DMPlex, for the lifetime of the object.
class VertexCoordinates {
 public:
  explicit VertexCoordinates(DM dm);
  ~VertexCoordinates();
  VertexCoordinates(const VertexCoordinates&) = delete;
  VertexCoordinates& operator=(const VertexCoordinates&) = delete;
  /// The coordinates (dim values) of a vertex point.
  const PetscScalar* operator()(PetscInt vertex) const;

 private:
  Vec coords_ = nullptr;
  PetscSection section_ = nullptr;
  const PetscScalar* a_ = nullptr;
};

class FeMesh {
 public:
  /// Builds or reads the mesh of `spec` and distributes it over `comm`; errors name `deck_file`.
  FeMesh(const MeshSpec& spec, const std::string& deck_file, MPI_Comm comm);
  ~FeMesh();
  FeMesh(const FeMesh&) = delete;
  FeMesh& operator=(const FeMesh&) = delete;

  DM dm() const { return dm_; }
  MPI_Comm comm() const { return comm_; }
  const ReferenceElement& element() const { return *ref_; }
  int dim() const { return dim_; }
  int nodes_per_cell() const { return ref_->nodes; }
  int gauss_points_per_cell() const { return nq_; }
  int local_cells() const { return ncells_; }
  long global_cells() const { return global_cells_; }
  long global_dofs() const { return global_dofs_; }
  /// The vertex points [vertex_begin, vertex_end) of this rank (owned and ghosts).
  PetscInt vertex_begin() const { return vstart_; }
  PetscInt vertex_end() const { return vend_; }
  /// First global row of this rank.
  PetscInt row_begin() const { return rstart_; }
  /// Global dof of component `comp` of a vertex, or -1 where another rank owns it.
  PetscInt global_dof(PetscInt vertex, int comp) const;
  /// Bounding box of the whole mesh (dim values each).
  const double* lower() const { return lo_; }
  const double* upper() const { return hi_; }
  /// Largest extent of the bounding box.
  double size() const;

  /// Local cells' vertex points (closure order), their offsets in the local vector and the
  /// global dofs of their component 0: cell c, node a at c * nodes + a.
  const std::vector<PetscInt>& cell_vertices() const { return cell_vertices_; }
  const std::vector<PetscInt>& cell_local_dofs() const { return cell_ldof_; }
  const std::vector<PetscInt>& cell_global_dofs() const { return cell_gdof_; }
  /// dN/dX at Gauss point g of cell c (column-major nodes x dim) and its weight * det J0.
  const double* dNdX(int c, int g) const {
    return &dNdX_[static_cast<std::size_t>(((c * nq_ + g) * ref_->nodes) * dim_)];
  }
  double weight(std::size_t k) const { return wdet_[k]; }
  /// dN/dX at the centre of cell c (natural coordinates 0; column-major nodes x dim), for
  /// the F-bar element's centroid deformation gradient.
  const double* dNdX_centre(int c) const {
    return &dNdX0_[static_cast<std::size_t>(c * ref_->nodes * dim_)];
  }
  const std::vector<double>& weights() const { return wdet_; }

 private:
  void create(const MeshSpec& spec, const std::string& deck_file);
  void number_dofs();
  void reference_geometry();

  MPI_Comm comm_;
  DM dm_ = nullptr;
  const ReferenceElement* ref_ = nullptr;
  int dim_ = 3, ncells_ = 0, nq_ = 0;
  long global_cells_ = 0, global_dofs_ = 0;
  PetscInt vstart_ = 0, vend_ = 0, cstart_ = 0, rstart_ = 0;
  PetscSection lsec_ = nullptr, gsec_ = nullptr;
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};
  std::vector<PetscInt> cell_vertices_, cell_ldof_, cell_gdof_;
  std::vector<double> dNdX_, dNdX0_, wdet_;
};

}  // namespace fe2dem
