// SPDX-License-Identifier: MIT
#include "micro/run.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>

#include "base/clock.h"
#include "base/error.h"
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

}  // namespace

nlohmann::json run_dem(Deck& deck, const RunOptions& opt) {
  using clock = std::chrono::steady_clock;
  for (const StageSpec& st : deck.stages)
    FE2DEM_CHECK(st.analysis.empty() || opt.analyses.count(st.analysis),
                 deck.file << ": stage '" << st.name << "' names the analysis '" << st.analysis
                           << "', which this run does not provide");
  OutputDir out(opt.out);
  System& s = deck.system;
  const RunSpec& run = deck.run;
  const int n_stages = static_cast<int>(deck.stages.size());
  std::vector<std::int64_t> stage_steps;
  std::int64_t total_steps = 0;
  for (const StageSpec& st : deck.stages) {
    stage_steps.push_back(std::max<std::int64_t>(1, std::llround(st.duration / s.dt)));
    total_steps += stage_steps.back();
  }
  StageRecord rec(columns(s));
  StageReference ref;
  const auto begin = [&](int k) {
    const StageSpec& st = deck.stages[k];
    s.particle_law = st.particle_law;
    s.wall_law = st.wall_law;
    s.gamma_b = st.gamma_b;
    s.gamma_br = st.gamma_br;
    s.begin_stage(st.growth, s.walls ? &st.walls : nullptr, s.cell ? &st.cell : nullptr);
  };
  // Swelling 2 stages: the volume fraction found by the search becomes the growth target.
  double growth_target = std::numeric_limits<double>::quiet_NaN();
  nlohmann::json search_trials;
  const auto set_growth_target = [&](double nu) {
    growth_target = nu;
    s.growth.until_volume_fraction = nu;
  };
  const auto search_growth_target = [&](int k) {
    const StageSpec& st = deck.stages[k];
    growth_target = std::numeric_limits<double>::quiet_NaN();
    search_trials = nullptr;
    if (!st.relaxed_pressure) return;
    PressureSearch ps = search_relaxed_pressure(s, st, stage_steps[k], opt.log);
    set_growth_target(ps.volume_fraction);
    s.growing = s.volume_fraction() < ps.volume_fraction;
    search_trials = std::move(ps.trials);
  };

  RunPosition pos;
  if (opt.restart) {
    // Stage controls first (they reset stage-start data), then the exact saved state.
    pos = read_run_position(*opt.restart);
    FE2DEM_CHECK(pos.stage >= 0 && pos.stage < n_stages,
                 "checkpoint '" << *opt.restart << "' is in stage " << pos.stage
                                << ", the deck has " << n_stages);
    begin(static_cast<int>(pos.stage));
    const std::size_t n_deck = s.particles.size();
    load_checkpoint(*opt.restart, s);
    FE2DEM_CHECK(s.particles.size() == n_deck,
                 "checkpoint '" << *opt.restart << "' holds " << s.particles.size()
                                << " particles, the deck " << n_deck
                                << "; restart with the deck that wrote it");
    FE2DEM_CHECK(pos.stage_columns == 0 || pos.stage_columns == rec.columns().size(),
                 "checkpoint '" << *opt.restart << "' records " << pos.stage_columns
                                << " columns per row, this version " << rec.columns().size());
    ref = {pos.stage_volume, pos.stage_height};
    if (deck.stages[pos.stage].relaxed_pressure) set_growth_target(pos.stage_growth_target);
    for (std::size_t i = 0; i + rec.columns().size() <= pos.stage_rows.size(); i += rec.columns().size())
      rec.add({pos.stage_rows.begin() + i, pos.stage_rows.begin() + i + rec.columns().size()});
  } else {
    s.initialize();
    begin(0);
    search_growth_target(0);
  }

  CsvWriter csv(out.path("timeseries.csv"), rec.columns());
  SnapshotWriter snaps(out.path("particles.h5"), out.path("particles.xmf"));
  const double v0 = opt.restart ? pos.reference_volume : s.volume();
  const std::int64_t first_step = s.step;
  const auto t_start = clock::now();
  auto t_last_print = t_start;
  nlohmann::json stages = nlohmann::json::array();
  double bottom_max = pos.stress_bottom_max, top_max = pos.stress_top_max;
  const auto position = [&](int k, std::int64_t first) {
    RunPosition p;
    p.stage = k;
    p.stage_first_step = first;
    p.reference_volume = v0;
    p.stress_bottom_max = bottom_max;
    p.stress_top_max = top_max;
    p.stage_volume = ref.volume;
    p.stage_height = ref.height;
    p.stage_growth_target = growth_target;
    p.stage_columns = rec.columns().size();
    for (const auto& r : rec.rows()) p.stage_rows.insert(p.stage_rows.end(), r.begin(), r.end());
    return p;
  };

  // A row of the time series; `to_csv` false for a stage's opening row, which repeats
  // the last row of the stage before (same state) with stage-relative strains reset.
  const auto record = [&](int stage, bool to_csv = true) {
    const Measurement m = measure(s);
    FE2DEM_CHECK(std::isfinite(m.kinetic_energy) && std::isfinite(m.pressure),
                 "the simulation became unstable (non-finite energy or stress) at t = "
                     << s.time << " s, step " << s.step << "; reduce run.dt");
    std::vector<double> r = row(s, m, stage, v0, ref);
    if (to_csv) csv.row(r);
    rec.add(std::move(r));
    if (s.walls) {
      bottom_max = std::max(bottom_max, m.wall_stress[4]);
      top_max = std::max(top_max, m.wall_stress[5]);
    }
    return m;
  };
  const auto open_stage = [&](int k, bool to_csv) {
    ref = {s.volume(), s.height()};
    rec.clear();
    record(k, to_csv);
  };

  if (!opt.restart) {
    open_stage(0, true);
    snaps.write(s);
  }
  std::int64_t stage_first = opt.restart ? pos.stage_first_step : s.step;
  for (int k = static_cast<int>(pos.stage); k < n_stages; ++k) {
    if (k != pos.stage || !opt.restart) {
      if (k != 0 || opt.restart) {
        begin(k);
        search_growth_target(k);
        open_stage(k, false);
      }
      stage_first = s.step;
    }
    const std::int64_t stage_end = stage_first + stage_steps[k];
    while (s.step < stage_end) {
      s.advance();
      const CrushingParams& crush = deck.stages[k].crushing;
      if (crush.active() && s.step % crush.check_every == 0) crush_particles(s, crush);
      if (s.step % run.record_every == 0 || s.step == stage_end) record(k);
      if (run.snapshot_every > 0 && s.step % run.snapshot_every == 0) snaps.write(s);
      if (run.checkpoint_every > 0 && s.step % run.checkpoint_every == 0) {
        std::ostringstream name;
        name << "checkpoint_" << std::setw(10) << std::setfill('0') << s.step << ".h5";
        save_checkpoint(out.path(name.str()).string(), s, position(k, stage_first));
      }
      if (opt.log && (s.step & 255) == 0) {
        const auto now = clock::now();
        if (std::chrono::duration<double>(now - t_last_print).count() >= run.progress_interval_s) {
          t_last_print = now;
          const double el = std::chrono::duration<double>(now - t_start).count();
          const double done = double(s.step - first_step);
          const double rate = done / el;
          const std::int64_t left = total_steps - s.step;
          *opt.log << "[dem] stage " << k + 1 << "/" << n_stages << " '" << deck.stages[k].name
                   << "'  step " << s.step << "/" << total_steps << " ("
                   << std::fixed << std::setprecision(1) << 100.0 * s.step / total_steps
                   << "%)  t = " << std::scientific << std::setprecision(3) << s.time
                   << " s  " << std::setprecision(2) << rate * s.particles.size()
                   << " particle-steps/s  ETA " << std::fixed << std::setprecision(0)
                   << left / rate << " s" << std::defaultfloat << std::endl;
        }
      }
    }
    const Measurement m = measure(s);
    nlohmann::json sj = state_json(s, m);
    sj["name"] = deck.stages[k].name;
    sj["solid"] = solid_json(m, run);
    if (deck.stages[k].relaxed_pressure) {
      sj["relaxed_pressure_target_Pa"] = *deck.stages[k].relaxed_pressure;
      sj["grown_to_volume_fraction"] = growth_target;
      if (!search_trials.is_null()) sj["relaxed_pressure_search"] = search_trials;
    }
    if (const std::string& a = deck.stages[k].analysis; !a.empty())
      sj[a] = opt.analyses.at(a)(deck.stages[k], rec, [&](const std::string& what) {
        return out.path(analysis_file(deck, k, what));
      });
    stages.push_back(sj);
    csv.flush();
  }
  if (run.snapshot_every == 0 || s.step % run.snapshot_every != 0) snaps.write(s);
  save_checkpoint(out.path("final.h5").string(), s, position(n_stages - 1, stage_first));
  if (run.contact_scatter) write_scatter(out.path("contact_scatter.csv"), s);

  const double elapsed = seconds_since(t_start);
  const Measurement m = measure(s);
  nlohmann::json summary;
  summary["fe2dem_version"] = FE2DEM_VERSION;
  summary["input_file"] = deck.file;
  summary["input"] = deck.as_read;
  summary["seed"] = deck.seed;
  summary["n_particles"] = s.particles.size();
  summary["steps"] = s.step - first_step;
  summary["dt_s"] = s.dt;
  summary["contact_duration_min_s"] = s.shortest_contact_duration();
  summary["simulated_time_s"] = s.time;
  summary["elapsed_s"] = elapsed;
  summary["particle_steps_per_s"] = elapsed > 0 ? double(s.step - first_step) * s.particles.size() / elapsed : 0.0;
  summary["neighbour_rebuilds"] = s.n_rebuilds();
  summary["restarted_from"] = opt.restart ? nlohmann::json(*opt.restart) : nlohmann::json();
  summary["stages"] = stages;
  summary["final"] = state_json(s, m);
  summary["volume_fraction_final"] = m.volume_fraction;
  summary["volumetric_strain_final"] = 1.0 - m.volume / v0;
  if (s.walls) {
    summary["stress_bottom_max_Pa"] = bottom_max;
    summary["stress_top_max_Pa"] = top_max;
  }
  summary["coordination_convention"] =
      "coordination_number Z = (2 M_pp + M_pw)/N; contacts_per_particle C = M/N (thesis eq. 21)";
  summary["stress_convention"] = "Cauchy, tension positive; pressure = -tr/3; wall stresses compression positive";
  write_json(out.path("summary.json"), summary);
  out.commit();
  return summary;
}

}  // namespace fe2dem
