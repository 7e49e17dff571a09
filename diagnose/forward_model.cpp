// SPDX-License-Identifier: MIT
#include "diagnose/forward_model.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>
#include <thread>

#include "base/error.h"
#include "micro/io/deck.h"
#include "micro/run.h"

namespace fe2dem {

namespace fs = std::filesystem;

namespace {

// Linear interpolation of y(x) on a branch whose x is monotonic (either direction).
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const std::size_t n = x.size();
  FE2DEM_CHECK(n >= 2, "a model branch with " << n << " records");
  const bool up = x.back() >= x.front();
  std::size_t k = 1;
  while (k + 1 < n && (up ? x[k] < at : x[k] > at)) ++k;
  const double dx = x[k] - x[k - 1];
  const double w = dx != 0 ? (at - x[k - 1]) / dx : 1.0;
  return y[k - 1] + std::clamp(w, 0.0, 1.0) * (y[k] - y[k - 1]);
}

struct Branch {
  std::vector<double> strain, top, bottom;
};

// Halves s.dt until it is at most `max_fraction` of s's shortest contact duration; returns
// the factor by which it shrank (1: unchanged).
std::int64_t refine_dt(System& s, double max_fraction) {
  std::int64_t factor = 1;
  const double tc = s.shortest_contact_duration();
  while (s.dt > max_fraction * tc) {
    s.dt *= 0.5;
    factor *= 2;
  }
  return factor;
}

// Advances `steps` steps, recording the window-averaged platen stresses against the
// window's mean strain every `stride` steps. Stones that split make lighter fragments:
// where the time step then exceeds `max_fraction` of the shortest contact duration it is
// halved (the remaining steps, the stride and the crushing checks' interval doubled, so
// the wall's path and the clock stay the same).
void run_branch(System& s, CrushingParams& crush, std::int64_t& stride, double max_fraction, std::int64_t steps,
                double h0, Branch& b) {
  double sum_top = 0, sum_bottom = 0, sum_strain = 0;
  int n = 0;
  for (std::int64_t k = 1; k <= steps; ++k) {
    s.advance();
    if (crush.active() && s.step % crush.check_every == 0 && crush_particles(s, crush) > 0)
      if (const std::int64_t f = refine_dt(s, max_fraction); f > 1) {
        k *= f;
        steps *= f;
        stride *= f;
        crush.check_every *= static_cast<int>(f);
      }
    const WallBox& w = *s.walls;
    sum_top += w.normal_stress(5);
    sum_bottom += w.normal_stress(4);
    sum_strain += 1.0 - (w.wall(5).position - w.wall(4).position) / h0;
    ++n;
    if (k % stride == 0 || k == steps) {
      b.strain.push_back(sum_strain / n);
      b.top.push_back(sum_top / n);
      b.bottom.push_back(sum_bottom / n);
      sum_top = sum_bottom = sum_strain = 0;
      n = 0;
    }
  }
}

// Mean normal stress on the six walls, Pa (compression positive).
double wall_pressure(const System& s) {
  double p = 0;
  for (int w = 0; w < WallBox::n_walls; ++w) p += s.walls->normal_stress(w);
  return p / WallBox::n_walls;
}

}  // namespace

ForwardModel::ForwardModel(const Dataset& d, std::ostream* log) : d_(d) {
  const DiagnosisSettings& st = d.settings;
  threads_ = st.threads > 0 ? st.threads : std::max(1u, std::thread::hardware_concurrency());
  prepared_.resize(d.tests.size());
  initial_.resize(d.tests.size());
  bool first = true;
  double dt_fraction = 0;  // the deck's dt over its shortest contact duration, as generated
  for (std::size_t i = 0; i < d.tests.size(); ++i) {
    const MeasuredTest& t = d.tests[i];
    if (t.points.empty()) continue;
    // Equal cross-section area, scaled down to the model box; the test's slenderness.
    const double side_eq = t.mold_diameter * std::sqrt(M_PI) / 2;
    const double height = st.box * t.l0 / side_eq;
    const long long count = std::max<long long>(8, std::llround(st.particles_per_box * height / st.box));
    DeckSettings size;
    size.wall_box = Vec3(st.box, st.box, height);
    size.sample_count = count;
    size.sample_seed = st.seed;
    const auto load = [&] {
      try {
        return load_deck(st.model, {}, size);
      } catch (const Error& e) {
        FE2DEM_FAIL(d.file << ": key '" << st.key << ".particles_per_box' (" << st.particles_per_box << ") gives test '"
                           << t.name << "' " << count << " particles in " << st.box << " x " << st.box << " x "
                           << height << " m, which the model deck refuses: " << e.what());
      }
    };
    Deck deck = load();
    FE2DEM_CHECK(deck.system.walls.has_value(),
                 st.model << ": the diagnosis model deck needs a wall box (boundary.walls)");
    FE2DEM_CHECK(!deck.stages.empty(), st.model << ": the model deck needs its preparation stage");
    if (first) {
      units_ = deck.units;
      particle_law_ = deck.system.particle_law;
      wall_law_ = deck.system.wall_law;
      loading_time_ = st.loading_time * deck.units.to_si(dims::time);
      packing_seed_ = deck.seed;
      // The deck's time step as a fraction of its shortest contact duration (the lightest
      // particle as generated); compactions keep it for the prepared samples' masses.
      dt_fraction = deck.system.dt / deck.system.shortest_contact_duration();
      max_dt_fraction_ = deck.run.max_dt_fraction;
      deck_dt_ = deck.system.dt;
      first = false;
    }
    if (log)
      *log << "[diagnose] preparing the model sample of test '" << t.name << "': " << count
           << " particles in " << st.box << " x " << st.box << " x " << height << " m" << std::endl;
    RunOptions opt;
    opt.write_outputs = false;  // the prepared sample stays in memory
    InitialState& in = initial_[i];
    in.stated = t.nu0;
    in.stamp_pressure = deck.stages.front().relaxed_pressure.value_or(0.0);
    // The sample swelled to the stated volume fraction (swelling 1, thesis 4.2.1), the
    // preparation stage's rate and duration, relaxed for the rest of the stage with the
    // walls fixed; the deck's later stages (a hold at the stamp pressure) would move it off nu0.
    std::optional<System> at_nu0;
    if (st.initial_state != "stamp_pressure") {
      Deck v = deck;
      v.stages.resize(1);
      StageSpec& prep = v.stages.front();
      FE2DEM_CHECK(prep.growth.rate > 0, st.model << ": the preparation stage grows no particles (growth.rate), "
                                                     "so it cannot reach the stated volume fraction");
      prep.growth.until_volume_fraction = t.nu0;
      prep.relaxed_pressure.reset();
      run_dem(v, opt);
      in.swelled_pressure = wall_pressure(v.system);
      in.swelled_fraction = v.system.volume_fraction();
      at_nu0 = std::move(v.system);
    }
    const bool reachable = at_nu0 && std::abs(in.swelled_fraction - t.nu0) <= 0.005 && in.swelled_pressure <= in.allowed();
    if (st.initial_state == "volume_fraction" || (st.initial_state == "auto" && reachable)) {
      in.method = "volume_fraction";
      prepared_[i] = std::move(*at_nu0);
    } else {
      in.method = "stamp_pressure";
      run_dem(deck, opt);
      prepared_[i] = std::move(deck.system);
    }
    in.fraction = prepared_[i].volume_fraction();
    in.pressure = wall_pressure(prepared_[i]);
    if (log)
      *log << "[diagnose]   initial state: " << in.method << ", nu = " << in.fraction << " (stated " << t.nu0
           << "), p0 = " << in.pressure << " Pa" << std::endl;
  }
  double sum = 0;
  std::size_t n = 0;
  double tc = std::numeric_limits<double>::infinity();
  for (System& s : prepared_) {
    for (double a : s.particles.radius) sum += a, ++n;
    if (s.particles.size() == 0) continue;
    s.particle_law = particle_law_;
    s.wall_law = wall_law_;
    tc = std::min(tc, s.shortest_contact_duration());
  }
  mean_radius_ = n ? sum / n : 0;
  // One time step for every test and candidate (so that a mechanism at its neutral values
  // reproduces the baseline bit for bit): the deck's fraction of the shortest contact
  // duration, for the prepared samples, which swelled and are heavier than as generated.
  if (!std::isfinite(tc)) return;
  dt_ = dt_fraction * tc;
  if (log)
    *log << "[diagnose] compaction time step " << dt_ / units_.to_si(dims::time) << " model time units ("
         << dt_fraction << " of the prepared samples' shortest contact duration; halved where a candidate's "
         << "laws or fragments make it more than " << max_dt_fraction_ << " of theirs)" << std::endl;
}

std::vector<Finding> ForwardModel::initial_state_findings() const {
  std::vector<Finding> out;
  for (std::size_t i = 0; i < d_.tests.size(); ++i) {
    const MeasuredTest& t = d_.tests[i];
    const InitialState& in = initial_[i];
    if (t.points.empty()) continue;
    std::ostringstream os;
    os.precision(4);
    bool ok = std::abs(in.fraction - in.stated) <= 0.005 && in.pressure <= in.allowed();
    if (in.method == "volume_fraction") {
      os << "the model sample is swelled to the stated nu0 = " << in.stated << " (reached " << in.fraction
         << ") and relaxed; it carries p0 = " << in.pressure << " Pa";
      if (!ok)
        os << ", above " << in.allowed() << " Pa (twice the stamp pressure): the model starts prestressed (a loose "
           << "sample at nu0 is not reachable with these laws at " << particles(static_cast<int>(i)) << " particles)";
    } else if (std::isnan(in.swelled_fraction)) {
      os << "the model sample is prepared at the stamp pressure (initial_state: stamp_pressure): nu = " << in.fraction
         << " against the stated nu0 = " << in.stated;
    } else {
      os << "nu0 = " << in.stated << " is not reachable at this size without prestress: swelled to nu0 the model "
         << "sample carries p0 = " << in.swelled_pressure << " Pa, above " << in.allowed()
         << " Pa (twice the stamp pressure); the model starts from the stamp pressure's"
         << " sample instead, at nu = " << in.fraction << " (p0 = " << in.pressure << " Pa). The walls' loose layer"
         << " weighs more in a small box: a larger " << d_.settings.key << ".particles_per_box (now " << d_.settings.particles_per_box
         << ") packs denser at the stamp pressure";
    }
    // A stamp-pressure sample that relaxed after its pressure search (a deck without a hold
    // at the stamp pressure) is not jammed: where its curve starts depends on the packing
    // (bench/diagnose/noise_size, docs/diagnose.md).
    const bool loose = in.method == "stamp_pressure" && in.stamp_pressure > 0 && in.pressure < 0.5 * in.stamp_pressure;
    if (loose) {
      os << "; at the end of its preparation it carries only p0 = " << in.pressure << " Pa, under half the stamp pressure ("
         << in.stamp_pressure << " Pa): it relaxed after the pressure search (no hold at the stamp pressure "
         << "in the model deck, or too short a one) and is not jammed at "
         << particles(static_cast<int>(i)) << " particles, so its curve's start depends on the packing";
      ok = false;
    }
    out.push_back({t.name, "initial_state", ok ? "ok" : "warning", os.str()});
  }
  return out;
}

double ForwardModel::physical_loading_time(int test) const {
  const MeasuredTest& t = d_.tests[test];
  if (t.has_time) {
    const LoadingSchedule s = schedule(t);
    if (s.loading_end > 0) return s.loading_end;
  }
  return t.max_strain() / t.strain_rate;
}

LoadingSchedule ForwardModel::schedule(const MeasuredTest& t) {
  LoadingSchedule s;
  const double peak = t.max_strain();
  double lowest = peak;
  for (const MeasuredPoint& p : t.points)
    if (p.branch == 1) lowest = std::min(lowest, p.strain);
  const auto add = [&](double time, double strain, int branch) {
    if (!s.time.empty() && time <= s.time.back()) {
      s.strain.back() = strain;  // no time between two points: the later strain stands
      return;
    }
    s.time.push_back(time);
    s.strain.push_back(strain);
    s.branch.push_back(branch);
  };
  if (!t.has_time) {
    // Constant press speed: all the data say.
    add(0, 0, 0);
    add(peak / t.strain_rate, peak, 0);
    s.loading_end = s.time.back();
    if (t.has_unloading) add(s.loading_end + (peak - lowest) / t.strain_rate, lowest, 1);
  } else {
    // The press as the time column has it, from the point of zero strain (extrapolated
    // back from the first two points when the record starts later).
    const MeasuredPoint& p0 = t.points.front();
    double t_zero = p0.time;
    if (p0.strain > 0) {
      const MeasuredPoint& p1 = t.points[1];
      const double rate = p1.time > p0.time && p1.strain > p0.strain ? (p1.strain - p0.strain) / (p1.time - p0.time)
                                                                     : t.strain_rate;
      t_zero = p0.time - p0.strain / rate;
    }
    add(0, 0, 0);
    for (const MeasuredPoint& p : t.points) {
      if (p.branch == 1 && s.loading_end == 0) s.loading_end = s.time.back();
      add(p.time - t_zero, p.strain, p.branch);
    }
    if (s.loading_end == 0) s.loading_end = s.time.back();
  }
  // A little beyond the last point (so that it is interpolated, not extrapolated), at the
  // last segment's speed: beyond the peak when the test does not unload, below the lowest
  // unloading strain when it does.
  const std::size_t n = s.time.size();
  const double rate = std::abs(s.strain[n - 1] - s.strain[n - 2]) / (s.time[n - 1] - s.time[n - 2]);
  const double extra = t.has_unloading ? 0.02 * (peak - lowest) + 1e-3 : 0.01 * peak + 1e-3;
  const double speed = rate > 0 ? rate : t.strain_rate;
  s.time.push_back(s.time.back() + extra / speed);
  s.strain.push_back(s.strain.back() + (t.has_unloading ? -extra : extra));
  s.branch.push_back(t.has_unloading ? 1 : 0);
  return s;
}

ModelCurve ForwardModel::run_test(int test, const CompactionSetup& setup) const {
  const MeasuredTest& t = d_.tests[test];
  System s = prepared_[test];
  s.particle_law = setup.particle_law;
  s.wall_law = setup.wall_law;
  s.dt = dt_;
  refine_dt(s, max_dt_fraction_);
  // Crushing checks as often in time as the mechanism's interval at the deck's dt.
  CrushingParams crush = setup.crushing;
  crush.check_every = std::max(1, static_cast<int>(std::lround(crush.check_every * deck_dt_ / s.dt)));
  const double h0 = s.walls->wall(5).position - s.walls->wall(4).position;
  // The test's press history on the model's clock: its loading takes loading_time_.
  const LoadingSchedule sch = schedule(t);
  const double clock = loading_time_ / sch.loading_end;
  const std::int64_t loading_steps = std::max<std::int64_t>(1, std::llround(loading_time_ / s.dt));
  std::int64_t stride = std::max<std::int64_t>(1, loading_steps / 400);
  std::array<WallMotion, WallBox::n_walls> motion{};
  motion[5].kind = WallMotion::Kind::Velocity;
  s.begin_stage(Growth{}, &motion, nullptr);
  Branch branch[2];
  for (std::size_t k = 0; k + 1 < sch.time.size(); ++k) {
    const std::int64_t steps = std::max<std::int64_t>(1, std::llround((sch.time[k + 1] - sch.time[k]) * clock / s.dt));
    // Inward speed towards the next point's strain from where the wall is (no drift).
    const double moved = h0 - (s.walls->wall(5).position - s.walls->wall(4).position);
    s.walls->wall(5).motion.speed = (sch.strain[k + 1] * h0 - moved) / (steps * s.dt);
    run_branch(s, crush, stride, max_dt_fraction_, steps, h0, branch[sch.branch[k + 1]]);
  }
  ModelCurve c;
  for (const MeasuredPoint& p : t.points) {
    const Branch& b = branch[p.branch];
    c.top.push_back(interpolate(b.strain, b.top, p.strain));
    c.bottom.push_back(interpolate(b.strain, b.bottom, p.strain));
  }
  return c;
}

std::vector<ModelCurve> ForwardModel::run(const std::function<CompactionSetup(int)>& setup) const {
  std::vector<int> todo;
  for (std::size_t i = 0; i < d_.tests.size(); ++i)
    if (!d_.tests[i].points.empty()) todo.push_back(static_cast<int>(i));
  std::vector<CompactionSetup> setups;
  for (int i : todo) setups.push_back(setup(i));
  std::vector<ModelCurve> out(d_.tests.size());
  std::atomic<std::size_t> next{0};
  std::vector<std::string> errors(todo.size());
  const auto worker = [&] {
    for (std::size_t k; (k = next++) < todo.size();) {
      try {
        out[todo[k]] = run_test(todo[k], setups[k]);
      } catch (const std::exception& e) {
        errors[k] = e.what();
      }
    }
  };
  const int n = std::min<int>(threads_, static_cast<int>(todo.size()));
  std::vector<std::thread> pool;
  for (int k = 1; k < n; ++k) pool.emplace_back(worker);
  worker();
  for (std::thread& th : pool) th.join();
  for (std::size_t k = 0; k < todo.size(); ++k)
    FE2DEM_CHECK(errors[k].empty(), "model run of test '" << d_.tests[todo[k]].name << "': " << errors[k]);
  return out;
}

}  // namespace fe2dem
