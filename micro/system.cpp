// SPDX-License-Identifier: MIT
#include "micro/system.h"

#include <cmath>
#include <limits>

#include "base/error.h"

namespace fe2dem {

double System::volume() const { return cell ? cell->volume() : walls->volume(); }

double System::height() const { return cell ? cell->H()(2, 2) : walls->extent()[2]; }

Vec3 System::branch(const ParticlePair& p) const {
  Vec3 r = particles.x[p.i] - particles.x[p.j];
  if (p.image) r -= cell->H() * p.shift.cast<double>();
  return r;
}

void System::begin_stage(const Growth& g, const std::array<WallMotion, WallBox::n_walls>* wall_motion,
                         const CellControl* cell_control) {
  growth = g;
  growing = g.rate != 0 &&
            (!g.until_volume_fraction || volume_fraction() < *g.until_volume_fraction);
  if (walls) {
    for (int w = 0; w < WallBox::n_walls; ++w)
      walls->wall(w).motion = wall_motion ? (*wall_motion)[w] : WallMotion{};
    walls->begin_stage(time);
  }
  if (cell) cell->begin_stage(time, cell_control ? *cell_control : CellControl{});
}

void System::initialize() {
  FE2DEM_CHECK(walls.has_value() != cell.has_value(),
               "the system needs exactly one boundary: walls or a periodic cell");
  FE2DEM_CHECK(dt > 0, "time step must be positive, got " << dt);
  FE2DEM_CHECK(particles.size() > 0, "the system has no particles");
  rebuild_lists();
  compute_forces();
}

void System::compute_forces() {
  Particles& P = particles;
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    P.f[i] = P.mass[i] * gravity - gamma_b * P.v[i];
    P.torque[i] = -gamma_br * P.radius[i] * P.radius[i] * P.omega[i];
  }
  const Mat3 H = cell ? cell->H() : Mat3::Zero();
  const Mat3 L = cell ? cell->L() : Mat3::Zero();
  const ContactSwitches on_particle(particle_law), on_wall(wall_law);

  for (ParticlePair& p : lists_.pairs()) {
    Vec3 r = P.x[p.i] - P.x[p.j];
    if (p.image) r -= H * p.shift.cast<double>();
    const double sum = P.radius[p.i] + P.radius[p.j];
    const double d2 = r.squaredNorm();
    if (d2 >= sum * sum) {
      p.release();
      continue;
    }
    const double d = std::sqrt(d2);
    ContactKinematics k;
    k.n = r / d;
    k.delta = sum - d;
    k.a_i = P.radius[p.i];
    k.a_j = P.radius[p.j];
    k.v_ij = P.v[p.i] - P.v[p.j];
    if (cell) k.v_ij += L * r;
    k.omega_i = P.omega[p.i];
    k.omega_j = P.omega[p.j];
    const ContactForce c = evaluate_contact<false>(particle_law, on_particle, k, dt, p.history);
    p.store(k.delta, c);
    P.f[p.i] += c.force;
    P.f[p.j] -= c.force;
    P.torque[p.i] += c.torque_i;
    P.torque[p.j] += c.torque_j;
  }

  if (walls) {
    for (int w = 0; w < WallBox::n_walls; ++w) walls->wall(w).force.setZero();
    for (WallPair& p : lists_.wall_pairs()) {
      Wall& wl = walls->wall(p.wall);
      const double delta = P.radius[p.i] - wl.distance(P.x[p.i]);
      if (delta <= 0) {
        p.release();
        continue;
      }
      ContactKinematics k;
      k.n = wl.inward_normal();
      k.delta = delta;
      k.a_i = P.radius[p.i];
      k.a_j = std::numeric_limits<double>::infinity();
      k.v_ij = P.v[p.i];
      k.v_ij[wl.axis] -= wl.velocity;
      k.omega_i = P.omega[p.i];
      k.omega_j = Vec3::Zero();
      const ContactForce c = evaluate_contact<true>(wall_law, on_wall, k, dt, p.history);
      p.store(delta, c);
      P.f[p.i] += c.force;
      P.torque[p.i] += c.torque_i;
      wl.force -= c.force;
    }
  }
}

void System::advance() {
  Particles& P = particles;
  const std::size_t n = P.size();
  const double h = 0.5 * dt;
  for (std::size_t i = 0; i < n; ++i) {
    P.v[i] += (h / P.mass[i]) * P.f[i];
    P.omega[i] += (h / P.inertia[i]) * P.torque[i];
  }
  if (cell) {
    const Mat3 L = cell->advance(time, dt, cell->needs_stress() ? stress() : Mat3::Zero());
    for (std::size_t i = 0; i < n; ++i) P.x[i] += dt * (P.v[i] + L * P.x[i]);
  } else {
    walls->advance(time, dt);
    for (std::size_t i = 0; i < n; ++i) P.x[i] += dt * P.v[i];
  }
  if (growing) {
    const double factor = std::exp(growth.rate * dt);
    for (std::size_t i = 0; i < n; ++i) P.set_radius(i, P.radius[i] * factor, density);
    if (growth.until_volume_fraction && volume_fraction() >= *growth.until_volume_fraction)
      growing = false;
  }
  time += dt;
  ++step;
  if (lists_.needs_rebuild(particles, cell ? &*cell : nullptr, walls ? &*walls : nullptr, skin)) rebuild_lists();
  compute_forces();
  for (std::size_t i = 0; i < n; ++i) {
    P.v[i] += (h / P.mass[i]) * P.f[i];
    P.omega[i] += (h / P.inertia[i]) * P.torque[i];
  }
}

void System::rebuild_lists() {
  lists_.rebuild(particles, cell ? &*cell : nullptr, walls ? &*walls : nullptr, skin, time);
}

}  // namespace fe2dem
