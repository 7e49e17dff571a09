// SPDX-License-Identifier: MIT
#pragma once
// Holding a packing at a fixed boundary until it is quasi-static (docs/fe2.md, "The hold"):
// the criteria the DEM field uses to call a packing static, and a relaxation that removes
// its kinetic energy on the packing's own time scale.
//
// Criteria, checked every `window` steps:
//  - stress_window: |sigma(t) - sigma(t - window)| / max(|sigma(t)|, stress_floor);
//  - unbalanced_force: the mean over the particles of the resultant contact (and body)
//    force on each, over the mean contact force: YADE's unbalancedForce(), PFC's
//    mechanical ratio (background damping is not a load and is left out);
//  - energy_ratio: kinetic energy (translation and rotation) over the elastic energy
//    stored in the contacts.
// Relaxation during the hold:
//  - none: the deck's dynamics (its background and contact damping);
//  - fire: FIRE (Bitzek et al., PRL 97, 170201, 2006) on the translations and the
//    rotations (rotations as a omega and torque / a, so that both are m/s and N): after
//    every step, v <- (1 - alpha) v + alpha |v| F/|F|; while the power F.v stays positive
//    for more than n_min steps the time step grows by f_inc up to dt_max_factor times the
//    deck's and alpha shrinks by f_alpha; when the power turns negative the velocities are
//    zeroed, the time step shrinks by f_dec and alpha is reset. The deck's dt is restored
//    at the end.
#include <cstdint>
#include <functional>

#include "base/types.h"

namespace fe2dem {

class System;

struct FireSettings {
  double dt_max_factor = 2.0;  ///< largest time step over the deck's
  int n_min = 5;               ///< steps of positive power before dt grows
  double f_inc = 1.1, f_dec = 0.5;
  double alpha_start = 0.1, f_alpha = 0.99;
};

struct QuasiStaticRule {
  enum class Criterion { StressWindow, UnbalancedForce, EnergyRatio };
  enum class Relaxation { None, Fire };
  Criterion criterion = Criterion::StressWindow;
  double tolerance = 1e-4;
  int window = 200;                  ///< steps between two checks
  std::int64_t max_steps = 20000;    ///< cap on the hold
  double stress_floor = 1e3;         ///< of the stress window's denominator, Pa
  Relaxation relaxation = Relaxation::None;
  FireSettings fire;
};

const char* criterion_name(QuasiStaticRule::Criterion c);
const char* relaxation_name(QuasiStaticRule::Relaxation r);

/// Mean resultant force on the particles over the mean contact force (infinite without
/// contact forces: a gas is not static).
double unbalanced_force_ratio(const System& s);
/// Kinetic over elastic energy (infinite without elastic energy).
double kinetic_elastic_ratio(const System& s);

struct HoldRecord {
  std::int64_t steps = 0;
  bool converged = true;
  double measure = 0;  ///< the criterion's value at the last check
};

/// Advances `s` at its current boundary (walls or cell as they are) until the rule's
/// criterion is at most its tolerance or max_steps are done; `after_step` (if any) runs
/// after every step, before the relaxation changes the velocities and s.dt (so s.dt is
/// the step's).
HoldRecord hold_until_static(System& s, const QuasiStaticRule& rule,
                             const std::function<void()>& after_step = {});

}  // namespace fe2dem
