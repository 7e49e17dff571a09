// SPDX-License-Identifier: MIT
#include "micro/run.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>

#include "base/clock.h"
#include "base/error.h"
#include "base/input.h"
#include "micro/crushing.h"
#include "micro/io/checkpoint.h"
#include "base/output.h"
#include "micro/io/snapshots.h"
#include "micro/preparation.h"
#include "micro/measurements.h"

namespace fe2dem {

namespace {

std::vector<std::string> columns(const System& s) {
  std::vector<std::string> c = {"time_s", "step", "stage", "kinetic_energy_J", "elastic_energy_J",
                                "energy_ratio", "coordination_number", "coordination_nonrattler",
                                "contacts_per_particle",
                                "contacts_particle", "contacts_wall", "stone_fraction",
                                "volume_fraction", "volume_m3", "volumetric_strain",
                                "stage_volumetric_strain", "stage_axial_strain",
                                "pressure_Pa", "deviatoric_stress_Pa", "stress_xx_Pa",
                                "stress_yy_Pa", "stress_zz_Pa", "stress_xy_Pa", "stress_xz_Pa",
                                "stress_yz_Pa", "com_x_m", "com_y_m", "com_z_m"};
  if (s.walls) {
    for (int w = 0; w < WallBox::n_walls; ++w)
      c.push_back("wall_stress_" + std::string(WallBox::name(w)) + "_Pa");
    for (int w = 0; w < WallBox::n_walls; ++w)
      c.push_back("wall_position_" + std::string(WallBox::name(w)) + "_m");
    c.push_back("mean_wall_stress_Pa");
    c.push_back("volume_fraction_bottom_half");
    c.push_back("volume_fraction_top_half");
  } else {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c.push_back("H" + std::to_string(i) + std::to_string(j) + "_m");
    // Engineering shear strains of the stage, F_ij + F_ji of F = H H_stage^-1 (the F that
    // a cell stage's target gives: simple shear puts gamma in F_xz), and the stage's time.
    for (const char* c2 : {"stage_shear_strain_yz", "stage_shear_strain_xz", "stage_shear_strain_xy", "stage_time_s"})
      c.push_back(c2);
  }
  return c;
}

// Volume and height at the start of the stage in progress (stage-relative strains).
struct StageReference {
  double volume = 0, height = 0;
};

std::vector<double> row(const System& s, const Measurement& m, int stage, double v0,
                        const StageReference& ref) {
  const Mat3& S = m.stress;
  std::vector<double> r = {m.time, double(s.step), double(stage), m.kinetic_energy,
                           m.elastic_energy, std::isfinite(m.energy_ratio) ? m.energy_ratio : -1.0,
                           m.coordination, m.coordination_nonrattler, m.contacts_per_particle,
                           double(m.contacts_particle),
                           double(m.contacts_wall), m.stone_fraction, m.volume_fraction, m.volume,
                           1.0 - m.volume / v0, 1.0 - m.volume / ref.volume,
                           1.0 - s.height() / ref.height, m.pressure, m.deviatoric, S(0, 0),
                           S(1, 1), S(2, 2),
                           0.5 * (S(0, 1) + S(1, 0)), 0.5 * (S(0, 2) + S(2, 0)),
                           0.5 * (S(1, 2) + S(2, 1)), m.centre_of_mass[0], m.centre_of_mass[1],
                           m.centre_of_mass[2]};
  if (s.walls) {
    r.insert(r.end(), m.wall_stress.begin(), m.wall_stress.end());
    r.insert(r.end(), m.wall_position.begin(), m.wall_position.end());
    r.push_back(m.mean_wall_stress);
    r.push_back(m.volume_fraction_bottom_half);
    r.push_back(m.volume_fraction_top_half);
  } else {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.push_back(s.cell->H()(i, j));
    const Mat3 F = s.cell->H() * s.cell->H_stage().inverse();
    for (const auto& [i, j] : {std::pair{1, 2}, std::pair{0, 2}, std::pair{0, 1}}) r.push_back(F(i, j) + F(j, i));
    r.push_back(m.time - s.cell->stage_t0());
  }
  return r;
}

nlohmann::json state_json(const System& s, const Measurement& m) {
  nlohmann::json j;
  j["time_s"] = m.time;
  j["volume_fraction"] = m.volume_fraction;
  j["energy_ratio"] = std::isfinite(m.energy_ratio) ? nlohmann::json(m.energy_ratio) : nlohmann::json();
  j["coordination_number"] = m.coordination;
  j["coordination_nonrattler"] = m.coordination_nonrattler;
  j["contacts_per_particle"] = m.contacts_per_particle;
  j["stone_fraction"] = m.stone_fraction;
  j["pressure_Pa"] = m.pressure;
  j["deviatoric_stress_Pa"] = m.deviatoric;
  if (s.walls) {
    j["mean_wall_stress_Pa"] = m.mean_wall_stress;
    j["stress_bottom_Pa"] = m.wall_stress[4];
    j["stress_top_Pa"] = m.wall_stress[5];
  }
  return j;
}

void write_scatter(const std::filesystem::path& path, const System& s) {
  CsvWriter csv(path, {"overlap_m", "normal_force_N", "overlap_over_delta_star", "delta_max_m"});
  for (const ParticlePair& p : s.pairs()) {
    if (!p.touching) continue;
    const double dstar =
        s.particle_law.normal.delta_star(s.particles.radius[p.i], s.particles.radius[p.j]);
    csv.row({p.delta, p.fn, p.delta / dstar, p.history.normal.delta_max});
  }
}

// The thesis's "solid" criteria (section 4.2): at rest (E_kin/E_el << 1) and a contact
// network (the thesis's C > 3, here on the coordination number without rattlers).
nlohmann::json solid_json(const Measurement& m, const RunSpec& run) {
  const bool rest = std::isfinite(m.energy_ratio) && m.energy_ratio < run.solid_energy_ratio;
  const bool contacts = m.coordination_nonrattler > run.solid_coordination;
  return {{"solid", rest && contacts}, {"energy_ratio_below", run.solid_energy_ratio},
          {"coordination_nonrattler_above", run.solid_coordination}};
}

// Output file of a stage analysis: "compaction.csv", or "compaction_STAGE.csv" when
// several stages run the same analysis.
std::string analysis_file(const Deck& deck, int k, const std::string& what) {
  const std::string& a = deck.stages[k].analysis;
  const auto same = std::count_if(deck.stages.begin(), deck.stages.end(),
                                  [&](const StageSpec& st) { return st.analysis == a; });
  std::string stage = deck.stages[k].name;
  for (char& c : stage)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) c = '_';
  return what + (same > 1 ? "_" + stage : "") + ".csv";
}

// One `fe2dem dem` run: the deck's system, its stages, records and outputs.
class DemJob {
 public:
  DemJob(Deck& deck, const RunOptions& opt);
  /// From the checkpoint of opt.restart, or from the deck's initial state.
  void start();
  /// Every stage from the current one to the last.
  void run_stages();
  /// Final snapshot and checkpoint, summary.json, outputs moved into DIR.
  nlohmann::json finish();

 private:
  void begin(int k);
  void set_growth_target(double nu);
  void search_growth_target(int k);
  void restart();
  RunPosition position(int k, std::int64_t first) const;
  Measurement record(int stage);
  void open_stage(int k);
  void run_stage(int k);
  void progress(int k);
  nlohmann::json stage_json(int k);

  Deck& deck_;
  const RunOptions& opt_;
  System& s_;
  std::optional<OutputDir> out_;  ///< none for a run in memory
  int n_stages_ = 0;
  std::vector<std::int64_t> stage_steps_;
  std::int64_t total_steps_ = 0, first_step_ = 0, stage_first_ = 0;
  StageRecord rec_;
  StageReference ref_;
  RunPosition pos_;
  // Swelling 2 stages: the volume fraction found by the search becomes the growth target.
  double growth_target_ = std::numeric_limits<double>::quiet_NaN();
  nlohmann::json search_trials_;
  std::unique_ptr<CsvWriter> csv_;
  std::unique_ptr<SnapshotWriter> snaps_;
  double v0_ = 0, bottom_max_ = 0, top_max_ = 0;
  std::chrono::steady_clock::time_point t_start_, t_last_print_;
  nlohmann::json stages_ = nlohmann::json::array();
  std::vector<double> series_;    ///< every row written to timeseries.csv (checkpoints carry it)
  std::int64_t run_first_step_ = 0;  ///< the step the run began at (before any restart)
};

// The analyses the stages name must be given, before anything is written.
const RunOptions& with_analyses_checked(const Deck& deck, const RunOptions& opt) {
  for (const StageSpec& st : deck.stages) {
    FE2DEM_CHECK(st.analysis.empty() || opt.analyses.count(st.analysis),
                 deck.file << ": stage '" << st.name << "' names the analysis '" << st.analysis
                           << "', which this run does not provide");
    FE2DEM_CHECK(st.analysis.empty() || opt.write_outputs,
                 deck.file << ": stage '" << st.name << "' names the analysis '" << st.analysis
                           << "', which writes files; this run keeps its results in memory");
  }
  return opt;
}

DemJob::DemJob(Deck& deck, const RunOptions& opt)
    : deck_(deck), opt_(with_analyses_checked(deck, opt)), s_(deck.system), rec_(columns(deck.system)) {
  if (opt.write_outputs) out_.emplace(opt.out);
  n_stages_ = static_cast<int>(deck.stages.size());
  for (const StageSpec& st : deck.stages) {
    stage_steps_.push_back(std::max<std::int64_t>(1, std::llround(st.duration / s_.dt)));
    total_steps_ += stage_steps_.back();
  }
}

void DemJob::begin(int k) {
  const StageSpec& st = deck_.stages[k];
  s_.particle_law = st.particle_law;
  s_.wall_law = st.wall_law;
  s_.gamma_b = st.gamma_b;
  s_.gamma_br = st.gamma_br;
  s_.begin_stage(st.growth, s_.walls ? &st.walls : nullptr, s_.cell ? &st.cell : nullptr);
}

void DemJob::set_growth_target(double nu) {
  growth_target_ = nu;
  s_.growth.until_volume_fraction = nu;
}

void DemJob::search_growth_target(int k) {
  const StageSpec& st = deck_.stages[k];
  growth_target_ = std::numeric_limits<double>::quiet_NaN();
  search_trials_ = nullptr;
  if (!st.relaxed_pressure) return;
  PressureSearch ps = search_relaxed_pressure(s_, st, stage_steps_[k], opt_.log);
  set_growth_target(ps.volume_fraction);
  s_.growing = s_.volume_fraction() < ps.volume_fraction;
  search_trials_ = std::move(ps.trials);
}

void DemJob::restart() {
  // Stage controls first (they reset stage-start data), then the exact saved state.
  const std::string& file = *opt_.restart;
  pos_ = read_run_position(file);
  // Only the deck that wrote the checkpoint continues it (older checkpoints hold no deck).
  if (!pos_.deck.empty())
    check_restart_deck(deck_.as_read, pos_.deck, file,
                       {"run.checkpoint_every", "run.snapshot_every", "run.progress_interval"});
  FE2DEM_CHECK(pos_.stage >= 0 && pos_.stage < n_stages_,
               "checkpoint '" << file << "' is in stage " << pos_.stage << ", the deck has " << n_stages_);
  begin(static_cast<int>(pos_.stage));
  const std::size_t n_deck = s_.particles.size();
  load_checkpoint(file, s_);
  FE2DEM_CHECK(s_.particles.size() == n_deck, "checkpoint '" << file << "' holds " << s_.particles.size()
                                                              << " particles, the deck " << n_deck
                                                              << "; restart with the deck that wrote it");
  FE2DEM_CHECK(pos_.stage_columns == 0 || pos_.stage_columns == rec_.columns().size(),
               "checkpoint '" << file << "' records " << pos_.stage_columns << " columns per row, this version "
                              << rec_.columns().size());
  ref_ = {pos_.stage_volume, pos_.stage_height};
  if (deck_.stages[pos_.stage].relaxed_pressure) set_growth_target(pos_.stage_growth_target);
  const std::size_t nc = rec_.columns().size();
  for (std::size_t i = 0; i + nc <= pos_.stage_rows.size(); i += nc)
    rec_.add({pos_.stage_rows.begin() + i, pos_.stage_rows.begin() + i + nc});
  // The record before the checkpoint, so that the outputs read as an uninterrupted run's.
  series_ = pos_.series_rows;
  if (!pos_.stages.empty()) stages_ = nlohmann::json::parse(pos_.stages);
}

void DemJob::start() {
  if (opt_.restart) {
    restart();
  } else {
    s_.initialize();
    begin(0);
    search_growth_target(0);
  }
  if (out_) {
    csv_ = std::make_unique<CsvWriter>(out_->path("timeseries.csv"), rec_.columns());
    const std::size_t nc = rec_.columns().size();
    for (std::size_t i = 0; i + nc <= series_.size(); i += nc)
      csv_->row({series_.begin() + std::ptrdiff_t(i), series_.begin() + std::ptrdiff_t(i + nc)});
    snaps_ = std::make_unique<SnapshotWriter>(out_->path("particles.h5"), out_->path("particles.xmf"));
    if (opt_.restart) {
      // The frames the interrupted run wrote up to its checkpoint, from beside the checkpoint.
      const std::filesystem::path previous = std::filesystem::path(*opt_.restart).parent_path() / "particles.h5";
      std::string why;
      if (snaps_->carry_over(previous, s_.step, why) == 0 && opt_.log)
        *opt_.log << "[dem] warning: no snapshots before the restart (" << why << "): particles.h5 starts at step "
                  << s_.step << std::endl;
    }
  }
  v0_ = opt_.restart ? pos_.reference_volume : s_.volume();
  first_step_ = s_.step;
  // A checkpoint of an older version holds no first step: read as 0.
  run_first_step_ = opt_.restart ? pos_.run_first_step : s_.step;
  t_start_ = t_last_print_ = std::chrono::steady_clock::now();
  bottom_max_ = pos_.stress_bottom_max;
  top_max_ = pos_.stress_top_max;
  if (!opt_.restart) {
    open_stage(0);
    if (snaps_) snaps_->write(s_);
  }
  stage_first_ = opt_.restart ? pos_.stage_first_step : s_.step;
}

RunPosition DemJob::position(int k, std::int64_t first) const {
  RunPosition p;
  p.stage = k;
  p.stage_first_step = first;
  p.reference_volume = v0_;
  p.stress_bottom_max = bottom_max_;
  p.stress_top_max = top_max_;
  p.stage_volume = ref_.volume;
  p.stage_height = ref_.height;
  p.stage_growth_target = growth_target_;
  p.stage_columns = rec_.columns().size();
  for (const auto& r : rec_.rows()) p.stage_rows.insert(p.stage_rows.end(), r.begin(), r.end());
  p.deck = deck_.as_read.dump();
  p.series_rows = series_;
  p.stages = stages_.dump();
  p.run_first_step = run_first_step_;
  return p;
}

// A row of the time series. A stage's opening row is the state the stage starts from (the
// last row of the stage before, or the state a growth search left), with the stage-relative
// strains reset: a curve cut at a stage starts at its start.
Measurement DemJob::record(int stage) {
  const Measurement m = measure(s_);
  FE2DEM_CHECK(std::isfinite(m.kinetic_energy) && std::isfinite(m.pressure),
               "the simulation became unstable (non-finite energy or stress) at t = "
                   << s_.time << " s, step " << s_.step << "; reduce run.dt");
  std::vector<double> r = row(s_, m, stage, v0_, ref_);
  if (csv_) {
    csv_->row(r);
    series_.insert(series_.end(), r.begin(), r.end());
  }
  rec_.add(std::move(r));
  if (s_.walls) {
    bottom_max_ = std::max(bottom_max_, m.wall_stress[4]);
    top_max_ = std::max(top_max_, m.wall_stress[5]);
  }
  return m;
}

void DemJob::open_stage(int k) {
  ref_ = {s_.volume(), s_.height()};
  rec_.clear();
  record(k);
}

void DemJob::progress(int k) {
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - t_last_print_).count() < deck_.run.progress_interval_s) return;
  t_last_print_ = now;
  const double el = std::chrono::duration<double>(now - t_start_).count();
  const double done = double(s_.step - first_step_);
  const double rate = done / el;
  const std::int64_t left = total_steps_ - s_.step;
  *opt_.log << "[dem] stage " << k + 1 << "/" << n_stages_ << " '" << deck_.stages[k].name << "'  step "
            << s_.step << "/" << total_steps_ << " (" << std::fixed << std::setprecision(1)
            << 100.0 * s_.step / total_steps_ << "%)  t = " << std::scientific << std::setprecision(3)
            << s_.time << " s  " << std::setprecision(2) << rate * s_.particles.size()
            << " particle-steps/s  ETA " << std::fixed << std::setprecision(0) << left / rate << " s"
            << std::defaultfloat << std::endl;
}

void DemJob::run_stage(int k) {
  const RunSpec& run = deck_.run;
  const std::int64_t stage_end = stage_first_ + stage_steps_[k];
  const CrushingParams& crush = deck_.stages[k].crushing;
  while (s_.step < stage_end) {
    s_.advance();
    if (crush.active() && s_.step % crush.check_every == 0) crush_particles(s_, crush);
    if (s_.step % run.record_every == 0 || s_.step == stage_end) record(k);
    if (snaps_ && run.snapshot_every > 0 && s_.step % run.snapshot_every == 0) snaps_->write(s_);
    if (out_ && run.checkpoint_every > 0 && s_.step % run.checkpoint_every == 0) {
      std::ostringstream name;
      name << "checkpoint_" << std::setw(10) << std::setfill('0') << s_.step << ".h5";
      save_checkpoint(out_->path(name.str()).string(), s_, position(k, stage_first_));
    }
    if (opt_.log && (s_.step & 255) == 0) progress(k);
  }
}

nlohmann::json DemJob::stage_json(int k) {
  const StageSpec& st = deck_.stages[k];
  const Measurement m = measure(s_);
  nlohmann::json sj = state_json(s_, m);
  sj["name"] = st.name;
  sj["solid"] = solid_json(m, deck_.run);
  if (st.relaxed_pressure) {
    sj["relaxed_pressure_target_Pa"] = *st.relaxed_pressure;
    sj["grown_to_volume_fraction"] = growth_target_;
    if (!search_trials_.is_null()) sj["relaxed_pressure_search"] = search_trials_;
  }
  if (!st.analysis.empty())
    sj[st.analysis] = opt_.analyses.at(st.analysis)(
        st, rec_, [&](const std::string& what) { return out_->path(analysis_file(deck_, k, what)); });
  return sj;
}

void DemJob::run_stages() {
  for (int k = static_cast<int>(pos_.stage); k < n_stages_; ++k) {
    if (k != pos_.stage || !opt_.restart) {
      if (k != 0 || opt_.restart) {
        begin(k);
        search_growth_target(k);
        open_stage(k);
      }
      stage_first_ = s_.step;
    }
    run_stage(k);
    stages_.push_back(stage_json(k));
    if (csv_) csv_->flush();
  }
}

nlohmann::json DemJob::finish() {
  const RunSpec& run = deck_.run;
  if (out_) {
    if (run.snapshot_every == 0 || s_.step % run.snapshot_every != 0) snaps_->write(s_);
    save_checkpoint(out_->path("final.h5").string(), s_, position(n_stages_ - 1, stage_first_));
    if (run.contact_scatter) write_scatter(out_->path("contact_scatter.csv"), s_);
  }
  const double elapsed = seconds_since(t_start_);
  const Measurement m = measure(s_);
  const std::int64_t steps = s_.step - first_step_;  // this process's (the rate's)
  nlohmann::json summary;
  summary["fe2dem_version"] = FE2DEM_VERSION;
  summary["input_file"] = deck_.file;
  summary["input"] = deck_.as_read;
  summary["seed"] = deck_.seed;
  summary["n_particles"] = s_.particles.size();
  summary["steps"] = s_.step - run_first_step_;  // the run's, restarts included
  summary["dt_s"] = s_.dt;
  summary["contact_duration_min_s"] = s_.shortest_contact_duration();
  summary["simulated_time_s"] = s_.time;
  summary["elapsed_s"] = elapsed;
  summary["particle_steps_per_s"] = elapsed > 0 ? double(steps) * s_.particles.size() / elapsed : 0.0;
  summary["neighbour_rebuilds"] = s_.n_rebuilds();
  summary["restarted_from"] = opt_.restart ? nlohmann::json(*opt_.restart) : nlohmann::json();
  summary["stages"] = stages_;
  summary["final"] = state_json(s_, m);
  summary["volume_fraction_final"] = m.volume_fraction;
  summary["volumetric_strain_final"] = 1.0 - m.volume / v0_;
  if (s_.walls) {
    summary["stress_bottom_max_Pa"] = bottom_max_;
    summary["stress_top_max_Pa"] = top_max_;
  }
  summary["coordination_convention"] =
      "coordination_number Z = (2 M_pp + M_pw)/N; contacts_per_particle C = M/N (thesis eq. 21)";
  summary["stress_convention"] = "Cauchy, tension positive; pressure = -tr/3; wall stresses compression positive";
  csv_.reset();
  snaps_.reset();
  if (out_) {
    write_json(out_->path("summary.json"), summary);
    out_->commit();
  }
  return summary;
}

}  // namespace

nlohmann::json run_dem(Deck& deck, const RunOptions& opt) {
  DemJob job(deck, opt);
  job.start();
  job.run_stages();
  return job.finish();
}

}  // namespace fe2dem
