// SPDX-License-Identifier: MIT
#include "diagnose/forward_model.h"

#include <algorithm>
#include <atomic>
#include <cmath>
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

// Advances `steps` steps, recording the window-averaged platen stresses against the
// window's mean strain every `stride` steps.
void run_branch(System& s, const CrushingParams& crush, std::int64_t steps, std::int64_t stride, double h0,
                Branch& b) {
  double sum_top = 0, sum_bottom = 0, sum_strain = 0;
  int n = 0;
  for (std::int64_t k = 1; k <= steps; ++k) {
    s.advance();
    if (crush.active() && s.step % crush.check_every == 0) crush_particles(s, crush);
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

}  // namespace

ForwardModel::ForwardModel(const Dataset& d, std::ostream* log) : d_(d) {
  const DiagnosisSettings& st = d.settings;
  threads_ = st.threads > 0 ? st.threads : std::max(1u, std::thread::hardware_concurrency());
  prepared_.resize(d.tests.size());
  bool first = true;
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
    Deck deck = load_deck(st.model, {}, size);
    FE2DEM_CHECK(deck.system.walls.has_value(),
                 st.model << ": the diagnosis model deck needs a wall box (boundary.walls)");
    FE2DEM_CHECK(!deck.stages.empty(), st.model << ": the model deck needs its preparation stage");
    if (first) {
      units_ = deck.units;
      particle_law_ = deck.system.particle_law;
      wall_law_ = deck.system.wall_law;
      loading_time_ = st.loading_time * deck.units.to_si(dims::time);
      first = false;
    }
    if (log)
      *log << "[diagnose] preparing the model sample of test '" << t.name << "': " << count
           << " particles in " << st.box << " x " << st.box << " x " << height << " m" << std::endl;
    RunOptions opt;
    opt.write_outputs = false;  // the prepared sample stays in memory
    run_dem(deck, opt);
    prepared_[i] = std::move(deck.system);
  }
  double sum = 0;
  std::size_t n = 0;
  for (const System& s : prepared_)
    for (double a : s.particles.radius) sum += a, ++n;
  mean_radius_ = n ? sum / n : 0;
}

double ForwardModel::physical_loading_time(int test) const {
  const MeasuredTest& t = d_.tests[test];
  return t.max_strain() / t.strain_rate;
}

ModelCurve ForwardModel::run_test(int test, const CompactionSetup& setup) const {
  const MeasuredTest& t = d_.tests[test];
  System s = prepared_[test];
  s.particle_law = setup.particle_law;
  s.wall_law = setup.wall_law;
  const WallBox& w0 = *s.walls;
  const double h0 = w0.wall(5).position - w0.wall(4).position;
  double peak = t.max_strain();
  double lowest = peak;
  for (const MeasuredPoint& p : t.points)
    if (p.branch == 1) lowest = std::min(lowest, p.strain);
  // Load a little beyond the last point unless the test unloads from its peak.
  const double target = t.has_unloading ? peak : 1.01 * peak + 1e-3;
  const double speed = target * h0 / loading_time_;
  const std::int64_t steps = std::max<std::int64_t>(1, std::llround(loading_time_ / s.dt));
  const std::int64_t stride = std::max<std::int64_t>(1, steps / 400);
  std::array<WallMotion, WallBox::n_walls> motion{};
  motion[5].kind = WallMotion::Kind::Velocity;
  motion[5].speed = speed;
  s.begin_stage(Growth{}, &motion, nullptr);
  Branch load;
  run_branch(s, setup.crushing, steps, stride, h0, load);
  Branch unload;
  if (t.has_unloading) {
    const double range = 1.02 * (peak - lowest) + 1e-3;
    motion[5].speed = -speed;
    s.begin_stage(Growth{}, &motion, nullptr);
    const std::int64_t back = std::max<std::int64_t>(2, std::llround(range * h0 / speed / s.dt));
    run_branch(s, setup.crushing, back, stride, h0, unload);
  }
  ModelCurve c;
  for (const MeasuredPoint& p : t.points) {
    const Branch& b = p.branch == 0 ? load : unload;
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
