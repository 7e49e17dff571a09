// SPDX-License-Identifier: MIT
#include "micro/preparation.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <ostream>

#include "base/error.h"

namespace fe2dem {

// Automated swelling 2 (thesis section 4.2.2): the volume fraction nu* to grow to, so
// that the sample - grown at the stage's rate until nu*, then relaxed at fixed radii for
// the rest of the stage - carries the target boundary pressure. Each trial runs the
// stage on a copy of the system; the growth path is shared (a trial continues from the
// state where the largest smaller trial stopped growing), so a trial costs its
// relaxation. Bracketing from `search_from` (upward, or downward when already above),
// then regula falsi on log p with bisection safeguards.
PressureSearch search_relaxed_pressure(const System& start, const StageSpec& st, std::int64_t steps,
                                       std::ostream* log) {
  const double target = *st.relaxed_pressure;
  std::map<double, System> grown;  // volume fraction -> state where growth stopped
  const std::int64_t end = start.step + steps, average_from = end - std::max<std::int64_t>(1, steps / 10);
  PressureSearch out;
  const auto trial = [&](double nu) {
    const auto it = grown.upper_bound(nu);
    System s = it == grown.begin() ? start : std::prev(it)->second;
    s.growth = st.growth;
    s.growth.until_volume_fraction = nu;
    s.growing = s.volume_fraction() < nu;
    while (s.growing && s.step < end) s.advance();
    FE2DEM_CHECK(!s.growing, "stage '" << st.name << "': growing to volume fraction " << nu
                                       << " takes longer than the stage; lengthen its duration");
    grown.emplace(nu, s);
    double sum = 0;
    int n = 0;
    while (s.step < end) {
      s.advance();
      if (s.step > average_from) {
        sum += s.boundary_pressure();
        ++n;
      }
    }
    const double p = n ? sum / n : s.boundary_pressure();
    out.trials.push_back({{"volume_fraction", nu}, {"relaxed_pressure_Pa", p}});
    if (log)
      *log << "[dem] stage '" << st.name << "': grown to nu = " << std::setprecision(5) << nu
           << ", relaxed pressure " << std::setprecision(4) << p << " Pa (target " << target
           << " Pa)" << std::defaultfloat << std::endl;
    return p;
  };
  const auto close = [&](double p) { return std::abs(p / target - 1.0) <= st.pressure_tolerance; };
  const double nu_start = start.volume_fraction();
  double lo = std::max(nu_start, st.search_from), p_lo = -1;
  double hi = lo, p_hi = trial(hi);
  if (close(p_hi)) {
    out.volume_fraction = hi;
    return out;
  }
  if (p_hi > target) {
    // Already above: bracket downward.
    for (;;) {
      lo = std::max(nu_start, hi - st.search_step);
      FE2DEM_CHECK(lo < hi, "stage '" << st.name << "': the relaxed pressure is above the target "
                                      << target << " Pa already at the stage's start");
      p_lo = trial(lo);
      if (close(p_lo)) {
        out.volume_fraction = lo;
        return out;
      }
      if (p_lo < target) break;
      hi = lo;
      p_hi = p_lo;
    }
  } else {
    for (;;) {
      lo = hi;
      p_lo = p_hi;
      hi += st.search_step;
      FE2DEM_CHECK(hi < 0.74, "stage '" << st.name << "': no volume fraction below 0.74 carries the "
                                        << "relaxed pressure " << target << " Pa");
      p_hi = trial(hi);
      if (close(p_hi)) {
        out.volume_fraction = hi;
        return out;
      }
      if (p_hi > target) break;
    }
  }
  double best = hi, best_err = std::abs(p_hi / target - 1);
  for (int it = 0; it < 40 && hi - lo > 1e-5; ++it) {
    const double w = hi - lo;
    double nu = 0.5 * (lo + hi);
    if (p_lo > 0 && p_hi > 0) {
      nu = lo + w * std::log(target / p_lo) / std::log(p_hi / p_lo);
      nu = std::clamp(nu, lo + 0.1 * w, hi - 0.1 * w);
    }
    const double p = trial(nu);
    if (std::abs(p / target - 1) < best_err) {
      best = nu;
      best_err = std::abs(p / target - 1);
    }
    if (close(p)) break;
    (p < target ? lo : hi) = nu;
    (p < target ? p_lo : p_hi) = p;
  }
  if (best_err > st.pressure_tolerance && log)
    *log << "[dem] warning: stage '" << st.name << "': closest relaxed pressure is off by "
         << 100 * best_err << " % (tolerance " << 100 * st.pressure_tolerance << " %)" << std::endl;
  out.volume_fraction = best;
  return out;
}

}  // namespace fe2dem
