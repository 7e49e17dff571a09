// SPDX-License-Identifier: MIT
#pragma once
// Verlet neighbour lists of a DEM system: every particle-particle pair (with its periodic
// image) and particle-wall pair closer than the skin, each carrying its contact's history.
// Rebuilt by binning when a particle may have moved, grown or been reached by a wall or
// the cell's deformation by more than the skin since the last build; histories of
// touching contacts carry over, matched by ContactKey.
#include <array>
#include <cstdint>
#include <vector>

#include "base/types.h"
#include "micro/cell/periodic_cell.h"
#include "micro/cell/walls.h"
#include "micro/contact/contact_law.h"
#include "micro/particles.h"

namespace fe2dem {

/// What a Verlet-list entry carries about its contact: whether it touches, the history,
/// and the last evaluation (for measurements and outputs).
struct ContactRecord {
  bool touching = false;
  ContactHistory history;
  double delta = 0;            ///< last overlap, m
  double fn = 0;               ///< last normal force, N
  Vec3 force = Vec3::Zero();   ///< last force on i (on the particle, for a wall), N

  /// The contact opened: its history ends.
  void release() {
    if (!touching) return;
    touching = false;
    history = ContactHistory{};
    delta = fn = 0;
    force.setZero();
  }
  void store(double overlap, const ContactForce& c) {
    touching = true;
    delta = overlap;
    fn = c.fn;
    force = c.force;
  }
  /// As doubles (the history, then overlap, normal force and force), for checkpoints and
  /// packed states; `touching` travels with the pair's identity.
  static constexpr std::size_t packed_size = ContactHistory::packed_size + 5;
  void pack(double* out) const {
    history.pack(out);
    out += ContactHistory::packed_size;
    out[0] = delta;
    out[1] = fn;
    for (int d = 0; d < 3; ++d) out[2 + d] = force[d];
  }
  void unpack(const double* in) {
    history.unpack(in);
    in += ContactHistory::packed_size;
    delta = in[0];
    fn = in[1];
    force = Vec3(in[2], in[3], in[4]);
  }
};

/// A particle-particle entry of the Verlet list: j's image sits at x_j + H shift.
struct ParticlePair : ContactRecord {
  std::uint32_t i = 0, j = 0;
  Int3 shift = Int3::Zero();
  bool image = false;  ///< shift != 0 (the partner is a periodic image)
};

/// A particle-wall entry of the Verlet list.
struct WallPair : ContactRecord {
  std::uint32_t i = 0;
  int wall = 0;
};

class NeighbourList {
 public:
  /// The state at the last build, against which the displacements are measured.
  struct Reference {
    std::vector<Vec3> x_ref;
    std::vector<double> a_ref;
    Mat3 H_ref = Mat3::Identity();
    std::array<double, WallBox::n_walls> wall_ref{};
  };

  /// Whether the lists may miss a pair closer than contact (one boundary: cell or walls).
  bool needs_rebuild(const Particles& P, const PeriodicCell* cell, const WallBox* walls, double skin) const;
  /// Wraps the positions into the cell and builds the lists within `skin`, in an order
  /// independent of the binning (by i, j, shift); `time` names the moment in errors.
  void rebuild(Particles& P, const PeriodicCell* cell, const WallBox* walls, double skin, double time);

  std::vector<ParticlePair>& pairs() { return pairs_; }
  const std::vector<ParticlePair>& pairs() const { return pairs_; }
  std::vector<WallPair>& wall_pairs() { return wall_pairs_; }
  const std::vector<WallPair>& wall_pairs() const { return wall_pairs_; }
  const Reference& reference() const { return ref_; }
  std::int64_t rebuilds() const { return n_rebuilds_; }
  /// Lists and reference exactly as saved.
  void restore(std::vector<ParticlePair> pairs, std::vector<WallPair> wall_pairs, Reference ref,
               std::int64_t n_rebuilds);

 private:
  std::vector<ParticlePair> pairs_;
  std::vector<WallPair> wall_pairs_;
  Reference ref_;
  std::int64_t n_rebuilds_ = 0;
};

}  // namespace fe2dem
