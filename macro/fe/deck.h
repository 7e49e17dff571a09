// SPDX-License-Identifier: MIT
#pragma once
// The `fe2dem macro` input deck (docs/macro.md): mesh, material, boundary conditions, load
// stepping and solver options. Everything is validated when the deck is read; numbers are SI.
#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "macro/material/registry.h"
#include "base/types.h"

namespace fe2dem {

/// Names of the coordinate axes, as decks and output columns spell them.
inline constexpr const char* kAxisNames[3] = {"x", "y", "z"};

/// A value as a function of the load-stepping time: constant, piecewise linear table
/// (constant beyond its ends), linear (rate * t) or sine (amplitude sin(2 pi t / period)).
struct History {
  enum class Kind { Constant, Table, Linear, Sine } kind = Kind::Constant;
  double value = 0, rate = 0, amplitude = 0, period = 1;
  std::vector<double> t, v;
  double at(double time) const;
};

struct BoundarySpec {
  std::string name;
  enum class Kind { Displacement, Traction } kind = Kind::Displacement;
  /// Where: the nodes on a coordinate plane (axis, min / max / both / a coordinate), or the
  /// faces of a Gmsh physical group ("Face Sets" value).
  int axis = -1;
  enum class Side { Min, Max, Both, At } side = Side::Min;
  double at = 0;
  int face_set = -1;
  /// Optional coordinate ranges the nodes must also lie in (a platen on part of a face).
  std::array<std::optional<std::array<double, 2>>, 3> within;
  /// Displacement components or nominal traction components (Pa, per reference area).
  std::array<std::optional<History>, 3> component;
  /// A platen: the displacement acts only while it pushes on the body; once the body would
  /// pull on it, the boundary is released (traction free) for the rest of the run.
  bool unilateral = false;
  /// Homogeneous displacement u = s(t) G X of every named component (a displacement
  /// boundary given as `gradient:`; component[i] then holds s(t)).
  bool affine = false;
  Mat3 gradient = Mat3::Zero();
  /// Prescribed value of component i at reference position X and time t.
  double value(int i, const Vec3& X, double t) const {
    return affine ? component[i]->at(t) * gradient.row(i).dot(X) : component[i]->at(t);
  }
};

/// A rigid drum (a cylinder of the given radius) rolling over the body's surface
/// (docs/roller.md). Its axis lies along the out-of-plane direction in 2D (z) and along y in
/// 3D; it moves along x, and its height (y in 2D, z in 3D) is either prescribed (sinkage)
/// or an unknown that carries the line load. The drum's angle is, in the rolling plane,
/// counter-clockwise from x towards the vertical axis.
struct DrumSpec {
  double radius = 0.6;
  /// The nodes the drum may touch (a `where` as for boundaries; default: the top plane).
  BoundarySpec surface;
  /// The axis's position along x.
  History position;
  /// Force control: the vertical load on the drum (N/m of drum width, in 3D too) ...
  std::optional<History> line_load;
  /// A vibrating drum (force control): an exciter's vertical force F0 sin(2 pi f (t - t0))
  /// per m of width on top of the line load while the drum rolls its passes (t0: the first
  /// pass's start, until the last one's end); every period is resolved by at least 8 steps.
  /// Without a drum mass it is quasi-static, so F0 stays below the static load (no lift-off).
  double vibration_force = 0, vibration_frequency = 0, vibration_from = 0, vibration_to = 0;
  /// The drum's vibrating mass (kg per m of drum width; 0: none, the quasi-static drum). With
  /// a mass, the height's equation under force control is the drum's equation of motion,
  /// m h'' = (upward force from the body) - (line load + exciter), integrated by Newmark's
  /// method with these gamma and beta (default: the average acceleration, no numerical
  /// damping); the layer itself stays quasi-static.
  double mass = 0, newmark_gamma = 0.5, newmark_beta = 0.25;
  /// ... or displacement control: the depth of the drum's lowest point below the
  /// surface's highest reference point (m, positive into the body).
  std::optional<History> sinkage;
  /// towed: free to rotate (no torque); torque: driven by `torque` (N m per m of width,
  /// counter-clockwise positive); rolling: turned as if it rolled without slip (angle =
  /// -(x - x(0)) / R); fixed: does not turn.
  enum class Rotation { Towed, Torque, Rolling, Fixed } rotation = Rotation::Towed;
  History torque;
  double friction = 0;  ///< Coulomb coefficient between drum and surface
  /// Penalty stiffnesses as multiples of E / h (traction per unit gap; h the surface
  /// element's size, E the material's stiffness scale), normal and tangential. Absent:
  /// the material's contact modulus / h (10 E / h; Cam Clay: its compaction modulus).
  std::optional<double> penalty, tangential_penalty;
  /// Augmented Lagrangian: at most this many multiplier (Uzawa) updates per step after
  /// Newton converges, until no nodal normal force changes by more than
  /// `augmentation_tolerance` of the largest (0: pure penalty).
  int augmentations = 0;
  double augmentation_tolerance = 1e-3;
  /// Rigid, frictionless slabs level with the surface's top beyond both of its ends along x
  /// (a paving joint, an approach): the drum may start and end on them and roll on and
  /// off the layer over their edges.
  bool abutments = false;
  /// The passes the position was built from (0: a position history was given), the path's
  /// ends and the time each pass ends.
  int passes = 0;
  double path_from = 0, path_to = 0;
  std::vector<double> pass_ends;
};

struct MeshSpec {
  std::string kind = "box";  ///< box | layer | gmsh
  int dim = 3;
  std::array<int, 3> cells{1, 1, 1};
  Vec3 lower = Vec3::Zero(), upper = Vec3::Ones();
  double grading = 1;  ///< layer: ratio of the top cell's thickness to the bottom cell's
  std::string file;    ///< gmsh: the .msh file (path as resolved from the deck's folder)
  /// The element (macro/fe/integrator.h): F-bar's share theta of the volume change taken
  /// from the cell's centre (`element: fbar`: 1, `{fbar: theta}`), or 0: the standard one.
  double fbar = 0;
};

struct StepControl {
  double end_time = 1, dt = 0.1, dt_min = 1e-6, dt_max = 0.1, grow = 1.5;
  int easy_iterations = 4;     ///< steps that converge in at most this many iterations grow dt
  int max_iterations = 25;     ///< Newton iterations before a step is cut back
  double output_interval = 0;  ///< field output every this much time (0: every step)
  int checkpoint_every = 0;    ///< accepted steps between checkpoints (0: final.h5 only)
  /// Newton also converges when ||R|| <= force_tolerance * the element forces' norm (see
  /// Solid); unset: 3 times the material's stress resolution (0 for Cam Clay: off).
  std::optional<double> force_tolerance;
};

/// A point whose history the run records (history.csv): the cell whose reference centroid
/// is nearest to `at`.
struct HistoryPoint {
  std::string name;
  Vec3 at = Vec3::Zero();
};

struct MacroDeck {
  std::string file, title;
  MeshSpec mesh;
  /// The material, by its registry name (macro/material/registry.h): elastic, Cam Clay, or
  /// (FE2, registered by coupling/) the DEM RVE that every Gauss point owns a copy of.
  std::shared_ptr<const MaterialModel> material;
  std::vector<BoundarySpec> boundary;
  std::optional<DrumSpec> drum;
  StepControl steps;
  std::string petsc_options;
  std::optional<double> initial_volume_fraction;
  std::vector<HistoryPoint> history;
  nlohmann::json echo;
};

/// Reads and validates a deck; `overrides` as for `fe2dem dem --set`.
MacroDeck load_macro_deck(const std::string& file, const std::vector<std::string>& overrides = {});

}  // namespace fe2dem
