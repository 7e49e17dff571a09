// SPDX-License-Identifier: MIT
#pragma once
// A rigid drum in frictional contact with the solid's surface (docs/roller.md): node to
// rigid cylinder, penalty in the normal and tangential directions (the normal one
// optionally augmented: Uzawa updates of a nodal multiplier), Coulomb stick/slip with a
// return map, history per node (its last committed position, tangential traction and
// normal multiplier).
//
// The drum's unknowns - its height under a line load, its angle when it is towed or driven
// by a torque - are eliminated: for the nodal positions of every residual evaluation they
// are solved from the drum's equilibrium (vertical force = the line load, torque = the
// applied one) by a small Newton iteration, so the load is held exactly at every iterate.
// A drum with a mass has its equation of motion in place of the vertical equilibrium
// (Newmark's method in time: the height's acceleration is that of the step's end, from the
// committed height, velocity and acceleration), the same monotone equation in the height.
// The solid's Jacobian then carries, besides each node's contact stiffness, the coupling
// of all nodes in contact through the unknowns (implicit function theorem: a rank-1 or
// rank-2 block over the contact nodes), and Newton keeps its quadratic rate.
//
// Coordinates: x (index 0) is the rolling direction, the vertical is the last axis (y in
// 2D, z in 3D), and in 3D the drum's axis lies along y. Forces and torques are per unit
// drum width in 2D (plane strain) and totals in 3D, where the line load is multiplied by
// the surface's width.
#include <petscmat.h>
#include <petscvec.h>

#include <array>
#include <vector>

#include "base/types.h"
#include "macro/fe/deck.h"
#include "macro/fe/mesh.h"
#include "macro/material/material_point.h"

namespace fe2dem {

class DrumContact {
 public:
  /// Selects the surface nodes and their areas; `material` sets the penalties' scales (its
  /// stiffness scale E for the deck's multiples, else its contact modulus). Errors name the
  /// deck: a path that leaves the surface's extent along x.
  DrumContact(const MacroDeck& deck, const FeMesh& mesh, const MaterialPoint& material);

  /// The contact at displacement x (global vector; owned rows) and time t: solves the drum's
  /// unknowns and every node's force. False when the drum's equations have no solution
  /// (e.g. a torque beyond what friction can carry); the reason in last_error(). Collective.
  bool evaluate(Vec x, double t);
  const std::string& last_error() const { return error_; }
  /// f -= the contact forces on the body (they are external loads; f is the residual).
  void subtract_forces(Vec f) const;
  /// The derivative of -(contact forces) at the last evaluation into A (added, assembled;
  /// collective).
  void add_jacobian(Mat A) const;
  /// Adopts the last evaluation as the committed state.
  void commit();
  /// A new step from the committed state: the multipliers back to their committed values.
  void begin_step();
  /// One augmented-Lagrangian update from the last evaluation (collective): the
  /// multipliers take the nodal normal forces; whether any changed by more than the
  /// tolerance (another solve is then due). False without augmentation.
  bool augment();
  int max_augmentations() const { return spec_.augmentations; }
  /// Whether the Jacobian may need entries outside the mesh's pattern (the coupling block).
  bool couples_nodes() const { return unknowns_ > 0; }

  /// The committed state (drum and per-node history) packed as doubles, and back.
  void pack(std::vector<double>& out) const;
  const double* unpack(const double* in, const double* end);
  /// The drum's own part of the state (the same on every rank): position, the height of its
  /// lowest point, angle.
  std::array<double, 3> pose() const { return {ca_, cv_, th_}; }
  /// Whether the drum has a mass (its height follows its equation of motion).
  bool inertial() const { return spec_.mass > 0; }

  /// The drum at the last evaluation (collective).
  struct Measures {
    double x = 0, height = 0, angle = 0;  ///< of the axis
    double sinkage = 0;  ///< the drum's lowest point below the surface's highest reference point
    Vec3 force = Vec3::Zero();  ///< on the drum from the body (N per m of width)
    double torque = 0;          ///< on the drum from the body, about its axis (N m per m)
    double line_load = 0;       ///< the prescribed load (force control) or NaN
    double contact_length = 0;  ///< between the outermost nodes in contact, along x
    double peak_pressure = 0;   ///< the largest nodal normal force over its area
    double abutment_force = 0;  ///< upward, from the abutments (N per m of width)
    /// The energy held in the layer's contact springs (J per m of width): the normal
    /// penalty's 1/2 k_n g^2 and the sticking tangential spring's 1/2 |t|^2 / k_t.
    double spring_energy = 0;
    /// A drum with a mass: the vertical velocity and acceleration of its axis (up
    /// positive) and its kinetic energy in that motion (J per m of width); 0 otherwise.
    double velocity = 0, acceleration = 0, kinetic_energy = 0;
    long nodes_in_contact = 0, nodes_slipping = 0;
  };
  Measures measures() const;
  /// The nodes in contact at the last evaluation (this rank's): reference and current x, the
  /// current height, normal pressure and shear traction (Pa, tangential traction along the
  /// drum's surface, counter-clockwise positive), whether it slips.
  struct NodeRow {
    double X, x, y, pressure, shear;
    bool slip;
  };
  std::vector<NodeRow> contact_rows() const;
  /// This rank's surface nodes: reference position and committed displacement (x, the
  /// drum's axis direction in 3D, vertical).
  struct SurfacePoint {
    Vec3 X, u;
  };
  std::vector<SurfacePoint> surface() const;

  double radius() const { return spec_.radius; }

 private:
  struct Node {
    PetscInt row;  ///< global row of its first component
    Vec3 X = Vec3::Zero();
    double area = 0, kn = 0, kt = 0;
    // committed
    Vec3 xn = Vec3::Zero();
    double taun[2] = {0, 0};
    double lamn = 0;  ///< normal multiplier (N), committed
    double lam = 0;   ///< and in this step's solves
    // last evaluation
    Vec3 x = Vec3::Zero(), f = Vec3::Zero();
    double tau[2] = {0, 0}, gap = 0, fn = 0;
    bool contact = false, slip = false;
  };
  /// A node's branch of the contact law: in contact or not, sticking or slipping; and the
  /// normal force (multiplier plus penalty; positive in contact) the kernel found there.
  struct Branch {
    bool contact = false, slip = false;
    double fn = 0;
  };
  /// The node kernel: the force on the body (dim values) and the torque on the drum about
  /// its axis (last entry) for a node at position x, drum at ca_ with its lowest point at
  /// height cv and angle th; fills the node's trial tangential traction, gap and flags when
  /// `keep` is set. With `on`, the node stays on that branch wherever x, cv and th put it
  /// (for derivatives: at a kink a central difference would average two branches, and
  /// Newton then converges linearly, as it did at the drum's turns); `seen` gets the branch.
  std::array<double, 4> kernel(Node& n, const Vec3& x, double cv, double th, bool keep, const Branch* on = nullptr,
                               Branch* seen = nullptr) const;
  /// The gap between a node at x and the drum with its lowest point at height cv.
  double gap(const Vec3& x, double cv) const;
  /// The same from the node's offsets from the drum: ra along x, e above its lowest point,
  /// and d = |x - centre|.
  double gap(double ra, double e, double d) const;
  /// Height and angle prescribed at time t (where they are not unknowns).
  double prescribed_height(double t) const;
  double prescribed_angle(double t) const;
  /// The line load at time t (force control), with the exciter's force of a vibrating drum.
  double load(double t) const;
  /// The highest drum height at which it touches a node or an abutment (first contact from
  /// above).
  double touching_height() const;
  /// The abutments' force on the drum with its lowest point at height cv (per m of width):
  /// upward and along x.
  std::array<double, 2> abutment_force(double cv) const;

  DrumSpec spec_;
  std::string file_;
  MPI_Comm comm_;
  int dim_ = 2, unknowns_ = 0;
  bool height_unknown_ = false, angle_unknown_ = false;
  double top_ = 0, width_ = 1, xlo_ = 0, xhi_ = 0;
  double abutment_stiffness_ = 0;  ///< per m of width (N/m/m)
  std::vector<Node> nodes_;
  /// A drum with a mass, over the step from the committed time to t: its inertial force
  /// m h'' with its lowest point at height cv (Newmark's acceleration at the step's end) and
  /// the derivative m dh''/dcv (both for the drum's whole width); {0, 0} without a mass, for
  /// a prescribed height, or at the committed time itself (the drum is then in equilibrium:
  /// the start at rest).
  std::array<double, 2> inertia(double cv, double t) const;

  // The drum: position, height of its lowest point and angle, committed (n) and at the
  // last evaluation; with a mass, its vertical velocity and acceleration too, and the
  // committed time.
  double can_ = 0, cvn_ = 0, thn_ = 0;
  double ca_ = 0, cv_ = 0, th_ = 0, t_ = 0;
  double tn_ = 0, vn_ = 0, an_ = 0, vel_ = 0, acc_ = 0;
  // The unknowns' Jacobian (inverse) at the last evaluation.
  double Jinv_[2][2] = {{0, 0}, {0, 0}};
  std::string error_;
};

}  // namespace fe2dem
