// SPDX-License-Identifier: MIT
#include "micro/quasi_static.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "micro/system.h"

namespace fe2dem {

const char* criterion_name(QuasiStaticRule::Criterion c) {
  switch (c) {
    case QuasiStaticRule::Criterion::StressWindow:
      return "stress_window";
    case QuasiStaticRule::Criterion::UnbalancedForce:
      return "unbalanced_force";
    case QuasiStaticRule::Criterion::EnergyRatio:
      return "energy_ratio";
  }
  return "?";
}

const char* relaxation_name(QuasiStaticRule::Relaxation r) {
  return r == QuasiStaticRule::Relaxation::Fire ? "fire" : "none";
}

double unbalanced_force_ratio(const System& s) {
  const Particles& P = s.particles;
  std::vector<Vec3> resultant(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) resultant[i] = P.mass[i] * s.gravity;
  double contact_sum = 0;
  long contacts = 0;
  for (const ParticlePair& p : s.pairs()) {
    if (!p.touching) continue;
    resultant[p.i] += p.force;
    resultant[p.j] -= p.force;
    contact_sum += p.force.norm();
    ++contacts;
  }
  for (const WallPair& p : s.wall_pairs()) {
    if (!p.touching) continue;
    resultant[p.i] += p.force;
    contact_sum += p.force.norm();
    ++contacts;
  }
  // Without contact forces nothing is balanced: a gas is not static.
  if (contact_sum == 0) return std::numeric_limits<double>::infinity();
  double unbalanced = 0;
  for (const Vec3& r : resultant) unbalanced += r.norm();
  return (unbalanced / double(P.size())) / (contact_sum / double(contacts));
}

double kinetic_elastic_ratio(const System& s) {
  const double elastic = s.elastic_energy();
  return elastic > 0 ? s.kinetic_energy() / elastic : std::numeric_limits<double>::infinity();
}

namespace {

/// FIRE's velocity mixing and time-step control, applied after every step.
class Fire {
 public:
  Fire(const FireSettings& f, double dt0) : f_(f), dt0_(dt0), alpha_(f.alpha_start) {}

  void after_step(System& s) {
    Particles& P = s.particles;
    const std::size_t n = P.size();
    double power = 0, v2 = 0, f2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double a = P.radius[i];
      power += P.f[i].dot(P.v[i]) + P.torque[i].dot(P.omega[i]);
      v2 += P.v[i].squaredNorm() + a * a * P.omega[i].squaredNorm();
      f2 += P.f[i].squaredNorm() + P.torque[i].squaredNorm() / (a * a);
    }
    if (power > 0) {
      const double scale = f2 > 0 ? std::sqrt(v2 / f2) : 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double a = P.radius[i];
        P.v[i] = (1 - alpha_) * P.v[i] + alpha_ * scale * P.f[i];
        P.omega[i] = (1 - alpha_) * P.omega[i] + alpha_ * scale * P.torque[i] / (a * a);
      }
      if (++positive_ > f_.n_min) {
        s.dt = std::min(s.dt * f_.f_inc, f_.dt_max_factor * dt0_);
        alpha_ *= f_.f_alpha;
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        P.v[i].setZero();
        P.omega[i].setZero();
      }
      s.dt *= f_.f_dec;
      alpha_ = f_.alpha_start;
      positive_ = 0;
    }
  }

 private:
  FireSettings f_;
  double dt0_, alpha_;
  int positive_ = 0;
};

}  // namespace

HoldRecord hold_until_static(System& s, const QuasiStaticRule& rule, const std::function<void()>& after_step) {
  using C = QuasiStaticRule::Criterion;
  HoldRecord rec;
  const double dt0 = s.dt;
  Fire fire(rule.fire, dt0);
  const bool relax = rule.relaxation == QuasiStaticRule::Relaxation::Fire;
  const auto floor_norm = [&](const Mat3& m) { return std::max(m.norm(), rule.stress_floor); };
  Mat3 before = rule.criterion == C::StressWindow ? s.stress() : Mat3::Zero();
  while (true) {
    for (int k = 0; k < rule.window; ++k) {
      s.advance();
      if (after_step) after_step();
      if (relax) fire.after_step(s);
    }
    rec.steps += rule.window;
    switch (rule.criterion) {
      case C::StressWindow: {
        const Mat3 after = s.stress();
        rec.measure = (after - before).norm() / floor_norm(after);
        before = after;
        break;
      }
      case C::UnbalancedForce:
        rec.measure = unbalanced_force_ratio(s);
        break;
      case C::EnergyRatio:
        rec.measure = kinetic_elastic_ratio(s);
        break;
    }
    if (rec.measure <= rule.tolerance) break;
    if (rec.steps >= rule.max_steps) {
      rec.converged = false;
      break;
    }
  }
  s.dt = dt0;
  return rec;
}

}  // namespace fe2dem
