// SPDX-License-Identifier: MIT
#pragma once
// Composition of the normal law and the three tangential resistances for one contact
// (design.md, "Contact law"). Conventions: n points from j to i; the force returned acts
// on i (j receives its opposite); the contact point lies at x_i - a'_i n = x_j + a'_j n
// with the corrected radii a' = a - delta/2 (Luding 2008), so that forces and torques
// conserve angular momentum exactly. For a wall, j is the wall (a_j = inf) and the contact
// point lies on the wall plane (a'_i = a_i - delta, a'_j = 0).
#include "micro/base/types.h"
#include "micro/contact/luding_normal.h"
#include "micro/contact/tangential.h"

namespace fe2dem {

/// All parameters of one interaction type (particle-particle or particle-wall).
struct ContactLaw {
  LudingNormalParams normal;
  TangentialParams sliding;  ///< kt, mu_s, mu_d, gamma_t
  TangentialParams rolling;  ///< kr, mu_r, gamma_r (quasi-force, N)
  TangentialParams torsion;  ///< ko, mu_o, gamma_o (quasi-force, N)
};

struct ContactHistory {
  NormalHistory normal;
  TangentialHistory sliding, rolling, torsion;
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

struct ContactForce {
  Vec3 force;            ///< on i, N
  Vec3 torque_i;         ///< on i, N m
  Vec3 torque_j;         ///< on j, N m
  double fn = 0;         ///< normal force (elastic + viscous), N
  double energy = 0;     ///< elastic energy (normal + springs), J
  Vec3 branch_i;         ///< contact point relative to the centre of i, m
};

/// Evaluates the contact and updates its history.
ContactForce evaluate_contact(const ContactLaw& law, const ContactKinematics& k, double dt,
                              ContactHistory& h);

}  // namespace fe2dem
