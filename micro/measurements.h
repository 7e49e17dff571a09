// SPDX-License-Identifier: MIT
#pragma once
// Scalar measurements of a DEM state (thesis section 4.2 "solid" criteria and more).
// Coordination: Z = (2 M_pp + M_pw) / N counts every contact at each particle it touches
// (the usual convention); the thesis's C = M / N (eq. 21) counts each contact once,
// M = M_pp + M_pw. Both are reported.
#include <array>

#include "base/types.h"
#include "micro/cell/walls.h"

namespace fe2dem {

class System;

struct Measurement {
  double time = 0;                ///< s
  double kinetic_energy = 0;      ///< translational + rotational (fluctuating), J
  double elastic_energy = 0;      ///< stored in the contacts, J
  double energy_ratio = 0;        ///< kinetic / elastic (inf when no elastic energy)
  int contacts_particle = 0;      ///< M_pp
  int contacts_wall = 0;          ///< M_pw
  double coordination = 0;        ///< Z
  double contacts_per_particle = 0;  ///< thesis C = M / N
  /// Z without rattlers: (sum of contacts - N1) / (N - N0 - N1), N0 and N1 the particles
  /// with no and with one contact (Goncu, Duran & Luding 2010).
  double coordination_nonrattler = 0;
  double stone_fraction = 0;      ///< particle contacts with delta >= delta*_max (stone-stone)
  double volume = 0;              ///< m^3
  double volume_fraction = 0;
  Mat3 stress = Mat3::Zero();     ///< Love-Weber Cauchy stress, tension positive, Pa
  double pressure = 0;            ///< -tr(stress)/3, Pa
  double deviatoric = 0;          ///< von Mises q of the symmetric stress, Pa
  Vec3 centre_of_mass = Vec3::Zero();  ///< m
  Vec3 momentum = Vec3::Zero();   ///< kg m/s (fluctuating velocities)
  std::array<double, WallBox::n_walls> wall_stress{};    ///< compression positive, Pa
  std::array<double, WallBox::n_walls> wall_position{};  ///< m
  double mean_wall_stress = 0;    ///< average over the six walls, Pa
  /// Wall box: solid fraction of the lower and upper half of the box (sphere volumes cut
  /// exactly at the mid-plane), for the thesis's "top half compacts more" (section 4.3.2).
  double volume_fraction_bottom_half = 0, volume_fraction_top_half = 0;
};

/// Volume of a sphere (centre height z, radius a) below the plane at height h, m^3.
double sphere_volume_below(double z, double a, double h);

Measurement measure(const System& s);

}  // namespace fe2dem
