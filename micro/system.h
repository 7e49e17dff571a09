// SPDX-License-Identifier: MIT
#pragma once
// The DEM system: particles, one boundary (six walls or a periodic cell), the contact
// laws, the Verlet neighbour lists with their contact histories (neighbour_list.h), the
// force loop and the velocity-Verlet integrator (system.cpp). The measurements of the
// state (stress, energies, contact power) are defined in measurements.cpp; particle
// splitting is crushing's (crushing.h).
#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "base/types.h"
#include "micro/cell/periodic_cell.h"
#include "micro/cell/walls.h"
#include "micro/contact/contact_law.h"
#include "micro/neighbour_list.h"
#include "micro/particles.h"

namespace fe2dem {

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
  /// Kinetic energy of the particles' (fluctuating) translations and rotations, J.
  double kinetic_energy() const;
  /// Contact duration of the stiffest, lightest pair (undamped), s.
  double shortest_contact_duration() const;
  /// Number of list rebuilds so far.
  std::int64_t n_rebuilds() const { return lists_.rebuilds(); }

  const std::vector<ParticlePair>& pairs() const { return lists_.pairs(); }
  const std::vector<WallPair>& wall_pairs() const { return lists_.wall_pairs(); }
  /// The lists themselves, for what changes the particles (crushing) and then rebuilds.
  NeighbourList& lists() { return lists_; }
  /// Rebuilds the lists now (wrapping positions into the cell), histories carried over.
  void rebuild_lists();
  /// Branch vector r_ij = x_i - (x_j + H shift), m.
  Vec3 branch(const ParticlePair& p) const;
  /// Contact point minus the particle centre for a wall contact (on the wall plane), m.
  Vec3 wall_lever(const WallPair& p) const {
    return -(particles.radius[p.i] - p.delta) * walls->wall(p.wall).inward_normal();
  }

  // ---- exact state access for checkpoint/restart ----
  using ListState = NeighbourList::Reference;
  const ListState& list_state() const { return lists_.reference(); }
  /// Restores lists and references exactly as saved (no force evaluation).
  void restore(std::vector<ParticlePair> pairs, std::vector<WallPair> wall_pairs, ListState ref,
               std::int64_t n_rebuilds) {
    lists_.restore(std::move(pairs), std::move(wall_pairs), std::move(ref), n_rebuilds);
  }

 private:
  void compute_forces();

  NeighbourList lists_;
};

}  // namespace fe2dem
