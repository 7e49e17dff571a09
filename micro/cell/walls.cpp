// SPDX-License-Identifier: MIT
#include "micro/cell/walls.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fe2dem {

namespace {
constexpr std::array<std::string_view, WallBox::n_walls> kNames = {
    "x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
}

std::string_view WallBox::name(int w) { return kNames.at(w); }

int WallBox::index(std::string_view name) {
  if (name == "bottom") return 4;
  if (name == "top") return 5;
  for (int w = 0; w < n_walls; ++w)
    if (kNames[w] == name) return w;
  return -1;
}

WallBox::WallBox(const Vec3& lo, const Vec3& hi) {
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {-1, 1}) {
      Wall& w = walls_[index(axis, side)];
      w.axis = axis;
      w.side = side;
      w.position = side < 0 ? lo[axis] : hi[axis];
      w.stage_start_position = w.position;
    }
}

Vec3 WallBox::lo() const {
  return {walls_[0].position, walls_[2].position, walls_[4].position};
}
Vec3 WallBox::hi() const {
  return {walls_[1].position, walls_[3].position, walls_[5].position};
}

double WallBox::area(int w) const {
  const Vec3 e = extent();
  const int a = walls_[w].axis;
  return e[(a + 1) % 3] * e[(a + 2) % 3];
}

void WallBox::begin_stage(double t0) {
  stage_t0_ = t0;
  for (Wall& w : walls_) w.stage_start_position = w.position;
}

void WallBox::advance(double t, double dt) {
  const Vec3 e = extent();
  for (int i = 0; i < n_walls; ++i) {
    Wall& w = walls_[i];
    const double inward = -w.side;  // sign of the inward direction along +axis
    const WallMotion& m = w.motion;
    switch (m.kind) {
      case WallMotion::Kind::Fixed:
        w.velocity = 0;
        break;
      case WallMotion::Kind::Sinusoid: {
        // Exact position at t + dt; the velocity is the mean over the step.
        const double s = t + dt - stage_t0_;
        const double d = 0.5 * m.amplitude * (1.0 - std::cos(2.0 * std::numbers::pi * s / m.period));
        const double new_pos = w.stage_start_position + inward * d;
        w.velocity = (new_pos - w.position) / dt;
        w.position = new_pos;
        continue;
      }
      case WallMotion::Kind::Velocity:
        w.velocity = inward * m.speed;
        break;
      case WallMotion::Kind::Servo: {
        // First-order servo: inward speed proportional to the stress deficit, saturating
        // at rate * box length (so an empty start does not fling the wall) once the deficit
        // reaches stress_scale (default: the target).
        const double scale = m.stress_scale > 0 ? m.stress_scale : m.stress;
        const double err = std::clamp((m.stress - normal_stress(i)) / scale, -1.0, 1.0);
        w.velocity = inward * m.rate * e[w.axis] * err;
        break;
      }
    }
    w.position += w.velocity * dt;
  }
}

}  // namespace fe2dem
