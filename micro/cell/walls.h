// SPDX-License-Identifier: MIT
#pragma once
// Six planar walls bounding a cuboid [lo, hi]. Each wall is fixed, moved by a prescribed
// function of time (the thesis's sinusoidal top-wall motion, or a constant speed), or
// servo-controlled to a target normal stress (pressure control, thesis section 4.2.3).
#include <array>
#include <string>
#include <string_view>

#include "base/types.h"

namespace fe2dem {

/// How one wall moves during a stage. Displacements and speeds are inward-positive.
struct WallMotion {
  enum class Kind { Fixed, Sinusoid, Velocity, Servo };
  Kind kind = Kind::Fixed;
  double amplitude = 0;  ///< Sinusoid: largest inward displacement, m
  double period = 0;     ///< Sinusoid: d(t) = amplitude (1 - cos(2 pi t / period)) / 2, s
  double speed = 0;      ///< Velocity: inward speed, m/s
  double stress = 0;     ///< Servo: target normal stress (compression positive), Pa
  double rate = 0;       ///< Servo: largest inward strain rate of the box, 1/s
  double stress_scale = 0;  ///< Servo: stress error at which the speed saturates, Pa (0: the target)
};

struct Wall {
  int axis = 0;                ///< 0, 1, 2 for x, y, z
  int side = -1;               ///< -1: the wall at lo[axis]; +1: at hi[axis]
  double position = 0;         ///< coordinate along axis, m
  double stage_start_position = 0;
  double velocity = 0;         ///< along +axis, m/s
  WallMotion motion;
  Vec3 force = Vec3::Zero();   ///< force exerted by the particles on the wall, N
  /// Unit normal pointing into the box.
  Vec3 inward_normal() const {
    Vec3 n = Vec3::Zero();
    n[axis] = -side;
    return n;
  }
  /// Distance of point x from the wall plane, positive inside the box, m.
  double distance(const Vec3& x) const { return side * (position - x[axis]); }
  /// Normal force pushing the wall outward (outward is +axis for side +1), N.
  double normal_force() const { return side * force[axis]; }
};

class WallBox {
 public:
  static constexpr int n_walls = 6;
  /// Wall index order: x_min, x_max, y_min, y_max, z_min (bottom), z_max (top).
  static int index(int axis, int side) { return 2 * axis + (side > 0 ? 1 : 0); }
  static std::string_view name(int w);
  /// Index of a wall name (x_min ... z_max, bottom, top); -1 when unknown.
  static int index(std::string_view name);

  WallBox() = default;
  WallBox(const Vec3& lo, const Vec3& hi);

  Wall& wall(int w) { return walls_[w]; }
  const Wall& wall(int w) const { return walls_[w]; }
  Vec3 lo() const;
  Vec3 hi() const;
  Vec3 extent() const { return hi() - lo(); }
  double volume() const { const Vec3 e = extent(); return e[0] * e[1] * e[2]; }
  /// Current area of wall w, m^2.
  double area(int w) const;
  /// Normal stress on wall w (compression positive), Pa.
  double normal_stress(int w) const { return walls_[w].normal_force() / area(w); }

  /// Starts a stage at time t0: each wall remembers where it stands.
  void begin_stage(double t0);
  double stage_t0() const { return stage_t0_; }
  void set_stage_t0(double t0) { stage_t0_ = t0; }  ///< for restart
  /// Moves the walls from time t to t + dt (servo walls use the last measured forces).
  void advance(double t, double dt);

 private:
  std::array<Wall, n_walls> walls_;
  double stage_t0_ = 0;
};

}  // namespace fe2dem
