// SPDX-License-Identifier: MIT
#pragma once
// Composition of the normal law and the three tangential resistances for one contact
// (design.md, "Contact law"). Conventions: n points from j to i; the force returned acts
// on i (j receives its opposite); the contact point lies at x_i - a'_i n = x_j + a'_j n
// with the corrected radii a' = a - delta/2 (Luding 2008), so that forces and torques
// conserve angular momentum exactly. For a wall, j is the wall (a_j = inf) and the contact
// point lies on the wall plane (a'_i = a_i - delta, a'_j = 0).
#include <algorithm>
#include <cmath>

#include "base/types.h"
#include "micro/contact/luding_normal.h"
#include "micro/contact/mastic.h"
#include "micro/contact/tangential.h"

namespace fe2dem {

/// All parameters of one interaction type (particle-particle or particle-wall).
struct ContactLaw {
  LudingNormalParams normal;
  TangentialParams sliding;  ///< kt, mu_s, mu_d, gamma_t
  TangentialParams rolling;  ///< kr, mu_r, gamma_r (quasi-force, N)
  TangentialParams torsion;  ///< ko, mu_o, gamma_o (quasi-force, N)
  MasticParams mastic;       ///< Maxwell mastic in parallel with the normal law (off by default)
  /// Coulomb limits on f_n + kc delta (Luding 2008: friction acts on adhesive contacts
  /// too; default) or on f_n alone (adhesion does not add frictional strength).
  bool adhesion_in_friction = true;
};

struct ContactHistory {
  NormalHistory normal;
  TangentialHistory sliding, rolling, torsion;
  MasticHistory mastic;
  /// Overlap the law does not see, m: the two fragments of a split particle start
  /// overlapping (split_particles, crushing.h). It follows the overlap down as they separate,
  /// so they never push each other apart, and resist only renewed approach.
  double offset = 0;

  /// As doubles, each sub-law's history in turn (normal, sliding, rolling, torsion, mastic)
  /// and the offset: checkpoints and packed states go through this, so a new sub-law's
  /// history is one more term here.
  static constexpr std::size_t packed_size = NormalHistory::packed_size + 3 * TangentialHistory::packed_size +
                                             MasticHistory::packed_size + 1;
  void pack(double* out) const {
    normal.pack(out);
    out += NormalHistory::packed_size;
    for (const TangentialHistory* t : {&sliding, &rolling, &torsion}) {
      t->pack(out);
      out += TangentialHistory::packed_size;
    }
    mastic.pack(out);
    out[MasticHistory::packed_size] = offset;
  }
  void unpack(const double* in) {
    normal.unpack(in);
    in += NormalHistory::packed_size;
    for (TangentialHistory* t : {&sliding, &rolling, &torsion}) {
      t->unpack(in);
      in += TangentialHistory::packed_size;
    }
    mastic.unpack(in);
    offset = in[MasticHistory::packed_size];
  }
};

/// Kinematics of one contact.
struct ContactKinematics {
  Vec3 n;               ///< unit normal, from j to i
  double delta = 0;     ///< overlap, m (> 0)
  double a_i = 0;       ///< radius of i, m
  double a_j = 0;       ///< radius of j, m (infinity for a wall)
  Vec3 v_ij;            ///< v_i - v_j of the centres (wall velocity for j), m/s
  Vec3 omega_i;         ///< angular velocity of i, rad/s
  Vec3 omega_j;         ///< angular velocity of j (zero for a wall), rad/s
};

/// Lever arms a'_i, a'_j from the centres to the contact point: a' = a - delta/2 (the
/// contact point splits the overlap), or against a wall a'_i = a_i - delta and a'_j = 0 (the
/// point on the wall plane, so that the Love-Weber sum over contact points is the traction).
struct ContactLevers {
  double i = 0, j = 0;
};
template <bool wall>
inline ContactLevers contact_levers(double a_i, double a_j, double delta) {
  return {a_i - (wall ? delta : 0.5 * delta), wall ? 0.0 : a_j - 0.5 * delta};
}
/// Velocity of i's contact point relative to j's: v_i - v_j - (a'_i omega_i + a'_j omega_j) x n.
inline Vec3 contact_point_velocity(const Vec3& v_ij, const Vec3& omega_i, const Vec3& omega_j,
                                   const ContactLevers& a, const Vec3& n) {
  return v_ij - (a.i * omega_i + a.j * omega_j).cross(n);
}

struct ContactForce {
  Vec3 force;            ///< on i, N
  Vec3 torque_i;         ///< on i, N m
  Vec3 torque_j;         ///< on j, N m
  double fn = 0;         ///< normal force (elastic + viscous), N
};

/// Which tangential resistances of a law can act, decided once per sweep rather than per
/// contact.
struct ContactSwitches {
  bool sliding, rolling, torsion;
  explicit ContactSwitches(const ContactLaw& law)
      : sliding(law.sliding.active()), rolling(law.rolling.active()), torsion(law.torsion.active()) {}
};

/// Evaluates the contact and updates its history; `wall` tells whether j is a wall
/// (k.a_j = inf), `on` is ContactSwitches(law). Forced inline: the innermost loop.
template <bool wall>
[[gnu::always_inline]] inline ContactForce evaluate_contact(const ContactLaw& law,
                                                            const ContactSwitches& on,
                                                            const ContactKinematics& kin, double dt,
                                                            ContactHistory& h) {
  ContactKinematics k = kin;
  if (h.offset > 0) [[unlikely]] {
    h.offset = std::min(h.offset, k.delta);
    k.delta -= h.offset;
    if (k.delta <= 0) return ContactForce{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.0};
  }
  const ContactLevers lever = contact_levers<wall>(k.a_i, k.a_j, k.delta);
  const double ai = lever.i, aj = lever.j;
  const Vec3& n = k.n;
  const Vec3 v_c = contact_point_velocity(k.v_ij, k.omega_i, k.omega_j, lever, n);
  const double delta_dot = -v_c.dot(n);

  ContactForce out;
  const NormalForce nf = luding_normal_force(law.normal, k.delta, delta_dot, k.a_i, k.a_j, h.normal);
  out.fn = nf.total;
  if (law.mastic.active()) out.fn += maxwell_force(law.mastic, delta_dot, dt, h.mastic);
  // Coulomb limits use the normal force shifted by the adhesion, f_n + kc delta, so that
  // friction acts on adhesive contacts too (Luding 2008), unless switched off.
  const bool shifted = law.adhesion_in_friction && !law.normal.is_linear();
  const double f_limit = out.fn + (shifted ? law.normal.kc * k.delta : 0.0);

  out.force = out.fn * n;
  out.torque_i.setZero();
  out.torque_j.setZero();
  if (on.sliding) {
    const Vec3 v_t = v_c + delta_dot * n;  // v_c minus its normal part
    const Vec3 ft =
        tangential_force(law.sliding, v_t, f_limit, dt, n, SpringSpace::Plane, h.sliding);
    out.force += ft;
    const Vec3 nxf = n.cross(ft);
    out.torque_i = -ai * nxf;  // (-a'_i n) x ft
    out.torque_j = -aj * nxf;  // (a'_j n) x (-ft)
  }
  if (on.rolling || on.torsion) {
    // Reduced contact radius a'_i a'_j / (a'_i + a'_j), -> a'_i for a wall.
    const double a_red = wall ? ai : ai * aj / (ai + aj);
    const Vec3 w = k.omega_i - k.omega_j;
    Vec3 q = Vec3::Zero();
    if (on.rolling) {
      const Vec3 v_r = a_red * w.cross(n);  // in the tangent plane
      q += a_red * n.cross(tangential_force(law.rolling, v_r, f_limit, dt, n, SpringSpace::Plane,
                                            h.rolling));
    }
    if (on.torsion) {
      const Vec3 v_o = a_red * w.dot(n) * n;
      q += a_red * tangential_force(law.torsion, v_o, f_limit, dt, n, SpringSpace::Axis, h.torsion);
    }
    out.torque_i += q;
    out.torque_j -= q;
  }
  return out;
}

/// The same for a contact of unknown kind (decided by k.a_j = inf for a wall).
inline ContactForce evaluate_contact(const ContactLaw& law, const ContactKinematics& k, double dt,
                                     ContactHistory& h) {
  const ContactSwitches on(law);
  return std::isinf(k.a_j) ? evaluate_contact<true>(law, on, k, dt, h)
                           : evaluate_contact<false>(law, on, k, dt, h);
}

/// Elastic energy stored in a contact (normal branch and the three springs), J.
double contact_energy(const ContactLaw& law, const ContactHistory& h, double delta, double a_i,
                      double a_j);

}  // namespace fe2dem
