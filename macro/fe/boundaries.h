// SPDX-License-Identifier: MIT
#pragma once
// The boundaries of the solid (docs/macro.md, "boundary"): the nodes each one selects (a
// coordinate plane, optionally within ranges, or a Gmsh face set), the constrained rows of
// displacement boundaries and their release (unilateral platens), and the unit nodal loads
// of traction boundaries (nominal, per reference area). Rigid contact with a drum is in
// drum.h; it selects its surface with select_nodes and weighs its nodes by face_areas.
#include <petscmat.h>
#include <petscvec.h>

#include <array>
#include <map>
#include <vector>

#include "base/types.h"
#include "macro/fe/deck.h"
#include "macro/fe/mesh.h"

namespace fe2dem {

/// The local vertices (from mesh.vertex_begin()) a boundary's `where` selects: a flag per
/// vertex; an error naming the deck and the boundary when it selects none (collective).
std::vector<char> select_nodes(const BoundarySpec& s, const MacroDeck& deck, const FeMesh& mesh);
/// The nodal areas of the cell faces whose nodes are all flagged in `on` (the integral of
/// each node's shape function over them, reference configuration), in every component's
/// row of a new global vector (collective; the caller destroys it).
Vec face_areas(const std::vector<char>& on, const FeMesh& mesh);

class Boundaries {
 public:
  /// Selects every boundary's nodes on `mesh` (errors name the deck's file and boundary).
  Boundaries(const MacroDeck& deck, const FeMesh& mesh);
  ~Boundaries();
  Boundaries(const Boundaries&) = delete;
  Boundaries& operator=(const Boundaries&) = delete;

  std::size_t size() const { return specs_.size(); }
  const BoundarySpec& spec(std::size_t b) const { return specs_[b]; }

  /// A constrained row: the global row (owned), its boundary and component, and the
  /// reference position of its node.
  struct Constraint {
    PetscInt row;
    int boundary, comp;
    Vec3 X;
  };
  /// The active constraints (a dof named by several boundaries belongs to the last one;
  /// released boundaries have none).
  const std::vector<Constraint>& constraints() const { return constraints_; }

  /// Frees a displacement boundary (traction free from now on).
  void release(std::size_t b);
  bool released(std::size_t b) const { return released_[b]; }
  const std::vector<char>& released_flags() const { return released_; }
  /// The released flags of a checkpoint.
  void set_released(const std::vector<char>& flags);
  /// Whether a unilateral boundary is pulled (the body in tension against it), given the
  /// internal force summed over its nodes.
  bool pulls(std::size_t b, const Vec3& reaction) const;

  /// Prescribed value of a boundary's components at time t.
  Vec3 value(std::size_t b, double t) const;
  /// The constrained rows of X set to their prescribed values at time t.
  void set_values(Vec X, double t) const;
  /// The constrained rows of the residual f: scale (x_i - u_i(t)).
  void constrain_residual(Vec f, Vec x, double t, double scale) const;
  /// The constrained rows and columns of A replaced by scale times the identity.
  void constrain_jacobian(Mat A, double scale) const;
  /// The nodal loads of the traction boundaries at time t into f (overwritten).
  void external_force(Vec f, double t) const;

  /// Mean of x over each boundary's nodes, per component it names (collective).
  Vec3 mean(std::size_t b, Vec x) const;
  /// Sum of f over each boundary's rows, per component (collective): the reactions when f
  /// holds the internal forces.
  std::vector<Vec3> sums(Vec f) const;

 private:
  void traction_loads(std::size_t b, const std::vector<char>& on, const FeMesh& mesh);
  void rebuild_constraints();

  MPI_Comm comm_;
  int dim_ = 3;
  PetscInt rstart_ = 0;
  std::vector<BoundarySpec> specs_;
  std::vector<char> released_;
  std::map<PetscInt, Constraint> constraint_map_;  ///< row -> the last boundary naming it
  std::vector<Constraint> constraints_;
  std::vector<std::vector<PetscInt>> rows_;  ///< per boundary: its owned rows
  std::vector<std::vector<int>> comps_;      ///< and their components
  std::vector<std::array<Vec, 3>> traction_unit_;  ///< per traction boundary: unit loads
};

}  // namespace fe2dem
