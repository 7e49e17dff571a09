// SPDX-License-Identifier: MIT
#include "micro/particles.h"

namespace fe2dem {

void Particles::resize(std::size_t n) {
  x.resize(n, Vec3::Zero());
  v.resize(n, Vec3::Zero());
  omega.resize(n, Vec3::Zero());
  f.resize(n, Vec3::Zero());
  torque.resize(n, Vec3::Zero());
  radius.resize(n, 0.0);
  mass.resize(n, 0.0);
  inertia.resize(n, 0.0);
  image.resize(n, Int3::Zero());
}

void Particles::add(const Vec3& position, double a, double density) {
  const std::size_t i = size();
  resize(i + 1);
  x[i] = position;
  set_radius(i, a, density);
}

double Particles::solid_volume() const {
  double s = 0;
  for (double a : radius) s += a * a * a;
  return 4.0 / 3.0 * std::numbers::pi * s;
}

}  // namespace fe2dem
