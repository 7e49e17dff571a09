// SPDX-License-Identifier: MIT
#pragma once
// The DEM system: particles, one boundary (six walls or a periodic cell), the contact
// laws, the Verlet neighbour lists with their contact histories, and the velocity-Verlet
// integrator.
#include <array>
#include <cstdint>
#include <optional>
#include <utility>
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

/// What a stage asks of the system besides the boundary motion.
struct Growth {
  double rate = 0;                         ///< g_r of a(t) = a0 exp(g_r t), 1/s
  std::optional<double> until_volume_fraction;  ///< stop growing once reached
};

class System {
 public:
  // ---- configuration (set before initialize()) ----
  Particles particles;
  double density = 0;           ///< kg/m^3
  ContactLaw particle_law;      ///< particle-particle
  ContactLaw wall_law;          ///< particle-wall
  double gamma_b = 0;           ///< background viscosity on translation, kg/s: f -= gamma_b v
  double gamma_br = 0;          ///< on rotation, kg/s: torque -= gamma_br a^2 omega
  Vec3 gravity = Vec3::Zero();  ///< m/s^2
  std::optional<WallBox> walls;
  std::optional<PeriodicCell> cell;
  double dt = 0;                ///< s
  double skin = 0;              ///< Verlet skin, m

  // ---- state ----
  double time = 0;
  std::int64_t step = 0;
  Growth growth;
  bool growing = false;

  /// Builds the lists and the forces at the current state.
  void initialize();
  /// One velocity-Verlet step.
  void advance();
  /// Starts a stage: growth and the boundary controls given.
  void begin_stage(const Growth& g, const std::array<WallMotion, WallBox::n_walls>* wall_motion,
                   const CellControl* cell_control);

  double volume() const;
  /// Pressure on the boundary: the mean normal stress of the six walls, or the
  /// Love-Weber pressure -tr(sigma)/3 of a periodic cell, Pa.
  double boundary_pressure() const;
  /// Extent of the sample along z (wall box height, or the cell's H_zz), m.
  double height() const;
  double volume_fraction() const { return particles.solid_volume() / volume(); }
  /// Love-Weber Cauchy stress (tension positive), contact + kinetic parts, Pa.
  Mat3 stress() const;
  /// Contact part of the Love-Weber stress, from the forces of the last evaluation, Pa.
  Mat3 contact_stress() const;
  /// Power the particles deliver to their particle-particle contacts, -sum_c f_c . v_c with
  /// v_c the relative velocity of the contact points (affine part included), W: what the
  /// springs store and the contacts dissipate. Its time integral is the RVE's internal
  /// work (the micro side of the Hill-Mandel condition). The rolling and torsion torques
  /// are not recorded per contact and are left out (exact for laws without them).
  double contact_power() const;
  /// Elastic energy stored in the contacts, J.
  double elastic_energy() const;
  /// Contact duration of the stiffest, lightest pair (undamped), s.
  double shortest_contact_duration() const;
  /// Splits particle i into two spheres of half its volume each (mass and momentum
  /// conserved), centred inside its envelope at +-(a - a/2^(1/3)) e (e a unit vector);
  /// the first keeps index i, the second is appended. Both continue the parent's contact
  /// histories; their mutual overlap is absorbed by the pair's overlap offset.
  void split_particle(std::size_t i, const Vec3& e) { split_particles({{i, e}}); }
  /// Several splits at once (distinct particles), with one rebuild of the lists.
  void split_particles(const std::vector<std::pair<std::size_t, Vec3>>& splits);
  /// Number of list rebuilds so far.
  std::int64_t n_rebuilds() const { return n_rebuilds_; }

  const std::vector<ParticlePair>& pairs() const { return pairs_; }
  const std::vector<WallPair>& wall_pairs() const { return wall_pairs_; }
  /// Branch vector r_ij = x_i - (x_j + H shift), m.
  Vec3 branch(const ParticlePair& p) const;
  /// Contact point minus the particle centre for a wall contact (on the wall plane), m.
  Vec3 wall_lever(const WallPair& p) const {
    return -(particles.radius[p.i] - p.delta) * walls->wall(p.wall).inward_normal();
  }

  // ---- exact state access for checkpoint/restart ----
  struct ListState {
    std::vector<Vec3> x_ref;
    std::vector<double> a_ref;
    Mat3 H_ref = Mat3::Identity();
    std::array<double, WallBox::n_walls> wall_ref{};
  };
  const ListState& list_state() const { return ref_; }
  /// Restores lists and references exactly as saved (no force evaluation).
  void restore(std::vector<ParticlePair> pairs, std::vector<WallPair> wall_pairs,
               ListState ref, std::int64_t n_rebuilds);

 private:
  bool needs_rebuild() const;
  void rebuild_lists();
  void compute_forces();
  void wrap_positions();

  std::vector<ParticlePair> pairs_;
  std::vector<WallPair> wall_pairs_;
  ListState ref_;
  std::int64_t n_rebuilds_ = 0;
};

}  // namespace fe2dem
