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

struct MeshSpec {
  std::string kind = "box";  ///< box | layer | gmsh
  int dim = 3;
  std::array<int, 3> cells{1, 1, 1};
  Vec3 lower = Vec3::Zero(), upper = Vec3::Ones();
  double grading = 1;  ///< layer: ratio of the top cell's thickness to the bottom cell's
  std::string file;    ///< gmsh: the .msh file (path as resolved from the deck's folder)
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

struct MacroDeck {
  std::string file, title;
  MeshSpec mesh;
  /// The material, by its registry name (macro/material/registry.h): elastic, Cam Clay, or
  /// (FE2, registered by coupling/) the DEM RVE that every Gauss point owns a copy of.
  std::shared_ptr<const MaterialModel> material;
  std::vector<BoundarySpec> boundary;
  StepControl steps;
  std::string petsc_options;
  std::optional<double> initial_volume_fraction;
  nlohmann::json echo;
};

/// Reads and validates a deck; `overrides` as for `fe2dem dem --set`.
MacroDeck load_macro_deck(const std::string& file, const std::vector<std::string>& overrides = {});

}  // namespace fe2dem
