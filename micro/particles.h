// SPDX-License-Identifier: MIT
#pragma once
// Spheres stored as structure of arrays. In a periodic cell v is the fluctuating
// velocity (the cell adds L x); with walls it is the full velocity.
#include <cstddef>
#include <numbers>
#include <vector>

#include "base/types.h"

namespace fe2dem {

struct Particles {
  std::vector<Vec3> x;        ///< centre, m
  std::vector<Vec3> v;        ///< velocity, m/s
  std::vector<Vec3> omega;    ///< angular velocity, rad/s
  std::vector<Vec3> f;        ///< force, N
  std::vector<Vec3> torque;   ///< torque, N m
  std::vector<double> radius; ///< m
  std::vector<double> mass;   ///< kg
  std::vector<double> inertia;///< kg m^2 (solid sphere, 2/5 m a^2)
  std::vector<Int3> image;    ///< periodic image counter (unwrapped x = x + H image)

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  /// Adds a particle at rest.
  void add(const Vec3& position, double a, double density);
  /// Sets the radius and the mass and inertia of a solid sphere of `density`.
  void set_radius(std::size_t i, double a, double density) {
    radius[i] = a;
    mass[i] = density * 4.0 / 3.0 * std::numbers::pi * a * a * a;
    inertia[i] = 0.4 * mass[i] * a * a;
  }
  double solid_volume() const;
};

}  // namespace fe2dem
