// SPDX-License-Identifier: MIT
#include "micro/contact/contact_law.h"

#include <cmath>

namespace fe2dem {

ContactForce evaluate_contact(const ContactLaw& law, const ContactKinematics& k, double dt,
                              ContactHistory& h) {
  const bool wall = std::isinf(k.a_j);
  // The contact point splits the overlap between two spheres; against a wall it lies on
  // the wall plane, so that the Love-Weber sum over contact points is the wall traction.
  const double ai = k.a_i - (wall ? k.delta : 0.5 * k.delta);
  const double aj = wall ? 0.0 : k.a_j - 0.5 * k.delta;
  // Reduced contact radius a'_i a'_j / (a'_i + a'_j), -> a'_i for a wall.
  const double a_red = wall ? ai : ai * aj / (ai + aj);
  const Vec3& n = k.n;

  // Relative velocity of the contact point (i minus j).
  const Vec3 v_c = k.v_ij - (ai * k.omega_i + aj * k.omega_j).cross(n);
  const double delta_dot = -v_c.dot(n);

  ContactForce out;
  const double dstar = law.normal.delta_star(k.a_i, k.a_j);
  const NormalForce nf = luding_normal_force(law.normal, k.delta, delta_dot, dstar, h.normal);
  out.fn = nf.total;
  out.energy = nf.energy;
  // Coulomb limits use the normal force shifted by the adhesion, f_n + kc delta, so that
  // friction acts on adhesive contacts too (Luding 2008).
  const double f_limit = nf.total + (law.normal.is_linear() ? 0.0 : law.normal.kc * k.delta);

  Vec3 force = nf.total * n;
  out.torque_i.setZero();
  out.torque_j.setZero();

  if (law.sliding.active()) {
    const Vec3 v_t = v_c + delta_dot * n;  // v_c minus its normal part
    const Vec3 ft = tangential_force(law.sliding, v_t, f_limit, dt, n, SpringSpace::Plane,
                                     h.sliding);
    force += ft;
    const Vec3 nxf = n.cross(ft);
    out.torque_i -= ai * nxf;  // (-a'_i n) x ft
    out.torque_j -= aj * nxf;  // (a'_j n) x (-ft)
    out.energy += tangential_energy(law.sliding, h.sliding);
  }
  if (law.rolling.active() || law.torsion.active()) {
    const Vec3 w = k.omega_i - k.omega_j;
    if (law.rolling.active()) {
      const Vec3 v_r = a_red * w.cross(n);  // in the tangent plane
      const Vec3 fr = tangential_force(law.rolling, v_r, f_limit, dt, n, SpringSpace::Plane,
                                       h.rolling);
      const Vec3 q = a_red * n.cross(fr);
      out.torque_i += q;
      out.torque_j -= q;
      out.energy += tangential_energy(law.rolling, h.rolling);
    }
    if (law.torsion.active()) {
      const Vec3 v_o = a_red * w.dot(n) * n;
      const Vec3 fo = tangential_force(law.torsion, v_o, f_limit, dt, n, SpringSpace::Axis,
                                       h.torsion);
      const Vec3 q = a_red * fo;
      out.torque_i += q;
      out.torque_j -= q;
      out.energy += tangential_energy(law.torsion, h.torsion);
    }
  }
  out.force = force;
  out.branch_i = -ai * n;
  return out;
}

}  // namespace fe2dem
