// SPDX-License-Identifier: MIT
#include "diagnose/synthesize.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>

#include "diagnose/dataset.h"
#include "diagnose/fit.h"
#include "diagnose/forward_model.h"
#include "diagnose/mechanisms.h"
#include "base/error.h"
#include "base/format.h"
#include "base/hash.h"
#include "base/input.h"
#include "base/output.h"

namespace fe2dem {

namespace fs = std::filesystem;

nlohmann::json synthesize_dataset(const std::string& generator_file, const fs::path& out_dir,
                                  const std::vector<std::string>& overrides, std::ostream* log) {
  InputMap root = InputMap::load(generator_file, overrides);
  const std::string base = fs::path(generator_file).parent_path().string();
  Dataset d;
  d.file = generator_file;
  d.name = root.string("name");
  auto sm = root.map("diagnosis");
  d.settings = read_diagnosis_settings(sm, base);
  // The generator may differ from the diagnosis's model in form: another deck (damping,
  // laws), size, packing seed, initial state, and a press whose speed varies.
  DiagnosisSettings gen = d.settings;
  std::string press = "constant";
  if (auto g = root.optional_map("generator")) {
    gen.key = "generator";
    if (g->has("model")) {
      gen.model = (fs::path(base) / g->string("model")).string();
      if (!fs::exists(gen.model)) g->fail("model", "an existing DEM deck (not found: " + gen.model + ")");
    }
    gen.particles_per_box = static_cast<int>(g->integer("particles_per_box", 8, 1000000, gen.particles_per_box));
    if (g->has("seed")) gen.seed = static_cast<std::uint64_t>(g->integer("seed", 0, (1LL << 62)));
    gen.initial_state = g->choice("initial_state", {"auto", "volume_fraction", "stamp_pressure"}, gen.initial_state);
    press = g->choice("press", {"constant", "haversine"}, press);
    g->finish();
  }
  std::vector<bool> other;
  for (InputMap& m : root.map_list("tests")) {
    MeasuredTest t;
    t.name = m.string("name");
    t.mold_diameter = m.number("mold_diameter", dims::length, Range::positive());
    t.l0 = m.number("l0", dims::length, Range::positive());
    t.nu0 = m.number("initial_volume_fraction", dims::none, Range::open(0, 1));
    t.press_speed = m.number("press_speed", dims::velocity, Range::positive());
    t.strain_rate = *t.press_speed / t.l0;
    t.temperature = 273.15 + m.number("temperature_C", dims::none, Range{-60, 250}, 20.0);
    t.measured_at = m.choice("measured_at", {"top", "bottom"}, "top") == "top" ? Platen::Top : Platen::Bottom;
    other.push_back(m.boolean("other_platen", false));
    t.has_other_platen = other.back();
    auto s = m.map("strain");
    const double emax = s.number("max", dims::none, Range::open(0, 0.6));
    const int n = static_cast<int>(s.integer("points", 5, 100000));
    // Time at a strain: constant speed, or a haversine press of the same mean speed,
    // strain = range (1 - cos(pi t / T)) / 2 over each branch.
    const auto time_at = [&](double from, double range, double strain) {
      const double T = range / t.strain_rate, f = std::abs(strain - from) / range;
      return press == "constant" ? f * T : T / M_PI * std::acos(std::clamp(1 - 2 * f, -1.0, 1.0));
    };
    for (int k = 1; k <= n; ++k) {
      MeasuredPoint p;
      p.strain = emax * k / n;
      p.time = time_at(0, emax, p.strain);
      t.points.push_back(p);
    }
    if (s.has("unload_to")) {
      const double to = s.number("unload_to", dims::none, Range::open(0, emax));
      const int nu = static_cast<int>(s.integer("unload_points", 2, 100000, 10));
      const double t_peak = t.points.back().time;
      for (int k = 1; k <= nu; ++k) {
        MeasuredPoint p;
        p.strain = emax - (emax - to) * k / nu;
        p.time = t_peak + time_at(emax, emax - to, p.strain);
        p.branch = 1;
        t.points.push_back(p);
      }
      t.has_unloading = true;
    }
    t.has_time = true;
    s.finish();
    m.finish();
    d.tests.push_back(std::move(t));
  }
  auto truth = root.map("truth");
  auto noise = root.map("noise");
  const double rel = noise.number("relative", dims::none, Range{0, 0.5});
  const auto seed = static_cast<std::uint64_t>(noise.integer("seed", 0, (1LL << 62)));
  noise.finish();

  OutputDir out(out_dir);
  Dataset generated = d;
  generated.settings = gen;
  ForwardModel fm(generated, log);
  const Mechanism* mech = nullptr;
  std::string mech_name = "none";
  std::optional<InputMap> mm = truth.optional_map("mechanism");
  if (mm) {
    mech_name = mm->string("name");
    mech = &find_mechanism(mech_name);
  }
  const Candidate c = make_candidate(mech, d, fm);
  std::vector<double> values;
  nlohmann::json truth_json = {{"mechanism", mech_name}};
  const std::size_t nb = baseline_params(fm).size();
  for (std::size_t i = 0; i < c.params.size(); ++i) {
    InputMap& from = i < nb ? truth : *mm;
    const ParamSpec& p = c.params[i];
    const double v = from.number(p.name, dims::none, Range{p.lo, p.hi});
    values.push_back(v);
    truth_json[p.name] = v;
  }
  if (mm) mm->finish();
  const double scale = truth.number("scale", dims::none, Range::positive());
  truth_json["scale"] = scale;
  truth.finish();
  root.finish();
  if (log) *log << "[synthesize] " << d.name << ": model runs with mechanism " << mech_name << std::endl;
  const std::vector<ModelCurve> curves = fm.run([&](int test) { return c.setup(values, test, fm); });

  NormalDeviates normal(seed);
  std::ostringstream y;
  y << "# Synthetic compaction data made by `fe2dem synthesize " << generator_file << "`\n"
    << "# (the generator's settings are in truth.json, which a diagnosis never reads).\n"
    << "# run: fe2dem diagnose dataset.yaml --out diagnosis\n"
    << "name: " << d.name << "\nsource: \"fe2dem synthesize\"\ntests:\n";
  for (std::size_t ti = 0; ti < d.tests.size(); ++ti) {
    const MeasuredTest& t = d.tests[ti];
    const std::string csv = t.name + ".csv";
    std::ofstream f(out.path(csv));
    f << "# synthetic test " << t.name << ": strain, stress on the " << (t.measured_at == Platen::Top ? "top" : "bottom")
      << " platen (kPa), time (s)" << (t.has_other_platen ? ", the other platen (kPa)" : "") << ", branch\n";
    f << "strain,stress_kPa,time_s" << (t.has_other_platen ? ",other_kPa" : "") << ",branch\n";
    f.precision(8);
    const std::vector<double> meas = curves[ti].measured(t), oth = curves[ti].other(t);
    for (std::size_t k = 0; k < t.points.size(); ++k) {
      const MeasuredPoint& p = t.points[k];
      const double s1 = std::max(0.0, scale * meas[k] * (1 + rel * normal()));
      f << p.strain << "," << s1 / 1e3 << "," << p.time;
      if (t.has_other_platen) f << "," << std::max(0.0, scale * oth[k] * (1 + rel * normal())) / 1e3;
      f << "," << (p.branch ? "unloading" : "loading") << "\n";
    }
    y << "  - name: " << t.name << "\n"
      << "    curve:\n      file: " << csv << "\n      strain: {column: strain, unit: \"1\"}\n"
      << "      stress: {column: stress_kPa, unit: kPa}\n      time: {column: time_s, unit: s}\n";
    if (t.has_other_platen) y << "      other_platen_stress: {column: other_kPa, unit: kPa}\n";
    y << "      branch: branch\n"
      << "    measured_at: " << (t.measured_at == Platen::Top ? "top" : "bottom") << "\n"
      << "    mold_diameter: " << format_number(t.mold_diameter, 10) << "\n    l0: " << format_number(t.l0, 10) << "\n"
      << "    initial_volume_fraction: " << format_number(t.nu0, 10) << "\n    press_speed: " << format_number(*t.press_speed, 10) << "\n"
      << "    temperature_C: " << format_number(t.temperature - 273.15, 10) << "\n";
  }
  const DiagnosisSettings& st = d.settings;
  y << "diagnosis:\n  model: " << fs::absolute(st.model).lexically_normal().string() << "\n  box: " << format_number(st.box, 10)
    << "\n  particles_per_box: " << st.particles_per_box << "\n  loading_time: " << format_number(st.loading_time, 10)
    << "\n  initial_state: " << st.initial_state << (st.seed ? "\n  seed: " + std::to_string(*st.seed) : std::string())
    << "\n  stress_floor: " << format_number(st.stress_floor, 10) << "\n  max_evaluations: " << st.max_evaluations
    << "\n  heldout_fraction: " << format_number(st.heldout_fraction, 10)
    << "\n  noise_replicates: " << st.noise_replicates << "\n";
  if (!st.candidates.empty()) {
    y << "  candidates: [";
    for (std::size_t k = 0; k < st.candidates.size(); ++k) y << (k ? ", " : "") << st.candidates[k];
    y << "]\n";
  }
  write_text_atomically(out.path("dataset.yaml"), y.str());
  truth_json["noise_relative"] = rel;
  truth_json["generator"] = {{"model", fs::absolute(gen.model).lexically_normal().string()},
                             {"particles_per_box", gen.particles_per_box}, {"press", press},
                             {"initial_state", gen.initial_state}};
  if (gen.seed) truth_json["generator"]["seed"] = *gen.seed;
  for (std::size_t ti = 0; ti < d.tests.size(); ++ti) {
    const InitialState& in = fm.initial_state(static_cast<int>(ti));
    truth_json["initial_state"][d.tests[ti].name] = {{"method", in.method}, {"volume_fraction", in.fraction},
                                                     {"pressure_Pa", in.pressure},
                                                     {"particles", fm.particles(static_cast<int>(ti))}};
  }
  truth_json["noise_seed"] = seed;
  nlohmann::json summary = {{"fe2dem_version", FE2DEM_VERSION}, {"input_file", generator_file},
                            {"dataset", (out_dir / "dataset.yaml").string()}, {"tests", d.tests.size()}};
  write_json(out.path("truth.json"), truth_json);
  write_json(out.path("summary.json"), summary);
  out.commit();
  return summary;
}

}  // namespace fe2dem
