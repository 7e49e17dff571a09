// SPDX-License-Identifier: MIT
#include "diagnose/dataset.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "base/error.h"
#include "base/format.h"
#include "base/csv_table.h"
#include "base/input.h"
#include "lab/mold_check.h"

namespace fe2dem {

namespace fs = std::filesystem;

double MeasuredTest::max_strain() const {
  double m = 0;
  for (const MeasuredPoint& p : points) m = std::max(m, p.strain);
  return m;
}

bool Dataset::has_curves() const {
  return std::any_of(tests.begin(), tests.end(), [](const MeasuredTest& t) { return !t.points.empty(); });
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A column of the curve CSV: {column: NAME, unit: UNIT} with the unit's factor to SI.
struct ColumnSpec {
  int index = -1;
  double factor = 1;
  std::string name, unit;
};

ColumnSpec read_column(InputMap& curve, const std::string& key, const CsvTable& csv,
                       const std::map<std::string, double>& units, const std::string& default_unit) {
  ColumnSpec c;
  auto m = curve.map(key);
  c.name = m.string("column");
  std::vector<std::string> names;
  for (const auto& [u, f] : units) names.push_back(u);
  c.unit = m.choice("unit", names, default_unit);
  c.factor = units.at(c.unit);
  m.finish();
  const auto& h = csv.header();
  const auto it = std::find(h.begin(), h.end(), c.name);
  if (it == h.end()) {
    std::ostringstream os;
    os << "a column of " << csv.file() << " (its header has:";
    for (const auto& n : h) os << " " << n;
    os << ")";
    curve.fail(key, os.str());
  }
  c.index = static_cast<int>(it - h.begin());
  return c;
}

const std::map<std::string, double> kStressUnits = {{"Pa", 1.0}, {"kPa", 1e3}, {"MPa", 1e6}};
const std::map<std::string, double> kStrainUnits = {{"1", 1.0}, {"percent", 1e-2}};
const std::map<std::string, double> kTimeUnits = {{"s", 1.0}, {"min", 60.0}};
const std::map<std::string, double> kLengthUnits = {{"m", 1.0}, {"mm", 1e-3}};

std::string where(const CsvTable& csv, const CsvTable::Row& r) {
  return csv.file() + ":" + std::to_string(r.line);
}

void read_curve(InputMap& curve, const fs::path& base, MeasuredTest& t) {
  const fs::path file = base / curve.string("file");
  t.curve_file = file.string();
  const CsvTable csv = CsvTable::read(t.curve_file);
  const ColumnSpec strain = read_column(curve, "strain", csv, kStrainUnits, "1");
  const ColumnSpec stress = read_column(curve, "stress", csv, kStressUnits, "Pa");
  std::optional<ColumnSpec> other, time, height;
  int branch = -1;
  if (curve.has("other_platen_stress")) other = read_column(curve, "other_platen_stress", csv, kStressUnits, "Pa");
  if (curve.has("time")) time = read_column(curve, "time", csv, kTimeUnits, "s");
  if (curve.has("height")) height = read_column(curve, "height", csv, kLengthUnits, "m");
  if (curve.has("branch")) branch = csv.column(curve.string("branch"));
  curve.finish();
  t.has_other_platen = other.has_value();
  t.has_time = time.has_value();
  t.has_height = height.has_value();
  const double big = 1e300;
  for (const CsvTable::Row& r : csv.rows()) {
    MeasuredPoint p;
    p.line = r.line;
    p.strain = csv.number(r, strain.index, -big, big) * strain.factor;
    p.stress = csv.number(r, stress.index, -big, big) * stress.factor;
    p.stress_other = other ? csv.number(r, other->index, -big, big) * other->factor : kNaN;
    p.time = time ? csv.number(r, time->index, -big, big) * time->factor : kNaN;
    p.height = height ? csv.number(r, height->index, 0, big) * height->factor : kNaN;
    if (branch >= 0) {
      const std::string& b = csv.cell(r, branch);
      if (b == "loading" || b == "0") {
        p.branch = 0;
      } else if (b == "unloading" || b == "1") {
        p.branch = 1;
      } else {
        FE2DEM_FAIL(where(csv, r) << ": column '" << csv.header()[branch] << "' is '" << b
                                  << "', expected loading or unloading (or 0 / 1)");
      }
    }
    if (!(p.strain >= 0 && p.strain < 1)) {
      std::ostringstream hint;
      if (strain.unit == "1" && p.strain >= 1 && p.strain < 100)
        hint << "; is the column in percent? then give strain: {column: " << strain.name
             << ", unit: percent}";
      FE2DEM_FAIL(where(csv, r) << ": strain " << p.strain << " (column '" << strain.name
                                << "', unit " << strain.unit
                                << ") is not a compaction strain in [0, 1)" << hint.str());
    }
    t.points.push_back(p);
  }
  FE2DEM_CHECK(t.points.size() >= 3,
               t.curve_file << ": " << t.points.size() << " points; a curve needs at least 3");
  // Loading first (strain non-decreasing), then at most one unloading branch (strain
  // non-increasing); compression positive.
  double peak = 0;
  for (const MeasuredPoint& p : t.points) peak = std::max(peak, p.stress);
  FE2DEM_CHECK(peak > 0, t.curve_file << ": no positive stress (column '" << stress.name
                                      << "'); stresses are compression positive");
  for (std::size_t k = 0; k < t.points.size(); ++k) {
    const MeasuredPoint& p = t.points[k];
    if (p.stress < -0.01 * peak)
      FE2DEM_FAIL(t.curve_file << ":" << p.line << ": stress " << p.stress << " Pa (column '"
                               << stress.name << "') is tensile beyond 1 % of the peak " << peak
                               << " Pa; stresses are compression positive");
    if (k == 0) continue;
    const MeasuredPoint& q = t.points[k - 1];
    if (p.branch < q.branch) {
      FE2DEM_FAIL(t.curve_file << ":" << p.line << ": a loading point after the unloading branch began "
                               << "(line " << q.line << "); give one curve per load step");
    }
    if (p.branch == 0 && p.strain < q.strain)
      FE2DEM_FAIL(t.curve_file << ":" << p.line << ": strain " << p.strain
                               << " falls below the previous point's " << q.strain
                               << " on the loading branch; loading strain must not decrease");
    if (p.branch == 1 && q.branch == 1 && p.strain > q.strain)
      FE2DEM_FAIL(t.curve_file << ":" << p.line << ": strain " << p.strain
                               << " rises above the previous point's " << q.strain
                               << " on the unloading branch; unloading strain must not increase");
    if (t.has_time && !(p.time >= q.time))
      FE2DEM_FAIL(t.curve_file << ":" << p.line << ": time " << p.time << " s is before the previous point's "
                               << q.time << " s");
  }
  t.has_unloading = t.points.back().branch == 1;
}

MeasuredTest read_test(InputMap& m, const fs::path& base) {
  MeasuredTest t;
  t.name = m.string("name");
  const std::string at = m.choice("measured_at", {"top", "bottom"}, "top");
  t.measured_at = at == "top" ? Platen::Top : Platen::Bottom;
  if (m.has("mixture")) {
    t.mixture = (base / m.string("mixture")).string();
    if (!fs::exists(t.mixture)) m.fail("mixture", "an existing recipe file (not found: " + t.mixture + ")");
  }
  const auto length_decimals = [&](const std::string& key) {
    return std::max(0, printed_decimals(m.string(key)) - 3);  // printed in m, checked in mm
  };
  t.mold_diameter = m.number("mold_diameter", dims::length, Range::positive());
  if (t.mold_diameter > 2) m.fail("mold_diameter", "a diameter in m (SI); " + std::to_string(t.mold_diameter) + " m is not a lab mold");
  t.l_decimals = length_decimals("l0");
  t.l0 = m.number("l0", dims::length, Range::positive());
  if (t.l0 > 2) m.fail("l0", "a height in m (SI); " + std::to_string(t.l0) + " m is not a lab sample");
  t.nu_decimals = printed_decimals(m.string("initial_volume_fraction"));
  t.nu0 = m.number("initial_volume_fraction", dims::none, Range::open(0, 1));
  if (m.has("press_speed")) t.press_speed = m.number("press_speed", dims::velocity, Range::positive());
  if (m.has("strain_rate")) {
    t.strain_rate = m.number("strain_rate", dims::rate, Range::positive());
  } else if (t.press_speed) {
    t.strain_rate = *t.press_speed / t.l0;
  } else {
    m.fail_here("give press_speed (m/s) or strain_rate (1/s)" + m.misspelling_hint({"press_speed", "strain_rate"}));
  }
  t.temperature = 273.15 + m.number("temperature_C", dims::none, Range{-60, 250}, 20.0);
  t.load_steps = static_cast<int>(m.integer("load_steps", 1, 1000, 1));
  if (auto f = m.optional_map("final")) {
    if (f->has("height")) {
      t.final_height = f->number("height", dims::length, Range::positive());
      if (*t.final_height > t.l0) f->fail("height", "a final height <= l0 = " + std::to_string(t.l0) + " m (compaction)");
    }
    if (f->has("volume_fraction")) {
      t.nu_decimals = std::min(t.nu_decimals, printed_decimals(f->string("volume_fraction")));
      t.final_volume_fraction = f->number("volume_fraction", dims::none, Range::open(0, 1));
    }
    if (f->has("compaction_percent")) {
      t.compaction_decimals = printed_decimals(f->string("compaction_percent"));
      t.printed_compaction_percent = f->number("compaction_percent", dims::none, Range{0, 100, false, true});
    }
    f->finish();
  }
  if (auto s = m.optional_map("stop")) {
    if (s->has("force")) t.force_limit = s->number("force", Dim{1, 1, -2}, Range::positive());
    if (s->has("stroke")) t.stroke_limit = s->number("stroke", dims::length, Range::positive());
    s->finish();
  }
  if (auto c = m.optional_map("curve")) read_curve(*c, base, t);
  m.finish();
  return t;
}

}  // namespace

DiagnosisSettings read_diagnosis_settings(InputMap& m, const std::string& base) {
  DiagnosisSettings s;
  s.model = (fs::path(base) / m.string("model")).string();
  if (!fs::exists(s.model)) m.fail("model", "an existing DEM deck (not found: " + s.model + ")");
  s.box = m.number("box", dims::length, Range::positive(), s.box);
  s.particles_per_box = static_cast<int>(m.integer("particles_per_box", 8, 1000000, s.particles_per_box));
  s.loading_time = m.number("loading_time", dims::none, Range::positive(), s.loading_time);
  if (m.has("seed")) s.seed = static_cast<std::uint64_t>(m.integer("seed", 0, (1LL << 62)));
  s.initial_state = m.choice("initial_state", {"auto", "volume_fraction", "stamp_pressure"}, s.initial_state);
  s.stress_floor = m.number("stress_floor", dims::none, Range{0, 1, false, true}, s.stress_floor);
  s.max_evaluations = static_cast<int>(m.integer("max_evaluations", 4, 100000, s.max_evaluations));
  s.optimizer = m.choice("optimizer", {"nelder_mead", "bobyqa"}, s.optimizer);
  if (m.has("candidates")) s.candidates = m.strings("candidates");
  s.heldout_fraction = m.number("heldout_fraction", dims::none, Range{0.05, 0.5}, s.heldout_fraction);
  s.threads = static_cast<int>(m.integer("threads", 0, 256, 0));
  s.noise_replicates = static_cast<int>(m.integer("noise_replicates", 0, 64, s.noise_replicates));
  m.finish();
  return s;
}

namespace {

std::string fmt(double x, int precision = 4) { return format_number(x, precision); }

}  // namespace

void check_consistency(const MeasuredTest& t, std::vector<Finding>& out) {
  const auto add = [&](const std::string& check, bool ok, const std::string& msg) {
    out.push_back({t.name, check, ok ? "ok" : "warning", msg});
  };
  // Mass conservation in the rigid mold and the printed compaction.
  if (t.final_height && t.final_volume_fraction) {
    MoldRow r;
    r.mixture = t.name;
    r.l0 = t.l0 * 1e3;
    r.nu0 = t.nu0;
    r.nu_final = *t.final_volume_fraction;
    r.l_final = *t.final_height * 1e3;
    r.compaction_percent = t.printed_compaction_percent.value_or(100.0 * (1 - t.final_height.value() / t.l0));
    r.l_decimals = t.l_decimals;
    r.nu_decimals = t.nu_decimals;
    r.compaction_decimals = t.compaction_decimals;
    const MoldRowCheck c = check_mold_row(r);
    add("mass_conservation", c.consistent,
        c.consistent ? "nu_f l_f / (nu0 l0) - 1 = " + fmt(c.mass_ratio_minus_one, 3) + " (printed digits allow " +
                           fmt(c.rounding_bound, 2) + ")"
                     : c.explanation);
    if (t.printed_compaction_percent)
      add("printed_compaction", c.printed_compaction_follows != "neither",
          "printed " + fmt(*t.printed_compaction_percent) + " %; from heights " +
              fmt(c.compaction_from_heights) + " %, from volume fractions " +
              fmt(c.compaction_from_fractions) + " % (follows: " + c.printed_compaction_follows + ")");
  }
  if (t.points.empty()) return;
  // The curve's last loading strain against the final height.
  if (t.final_height) {
    double last = 0;
    for (const MeasuredPoint& p : t.points)
      if (p.branch == 0) last = p.strain;
    const double from_h = 1 - *t.final_height / t.l0;
    const double tol = 0.5 * std::pow(10.0, -t.l_decimals) * 1e-3 * 2 / t.l0 + 2e-3;
    add("final_strain", std::abs(last - from_h) <= tol,
        "curve ends loading at strain " + fmt(last) + ", the final height gives " + fmt(from_h) +
            (std::abs(last - from_h) <= tol ? "" : " (elastic recovery after the stop, or a height/strain mismatch)"));
  }
  // Strain against the height column.
  if (t.has_height) {
    double worst = 0;
    int line = 0;
    for (const MeasuredPoint& p : t.points) {
      const double d = std::abs(p.strain - (1 - p.height / t.l0));
      if (d > worst) worst = d, line = p.line;
    }
    add("strain_vs_height", worst <= 1e-3,
        "printed strain vs (l0 - h)/l0: largest difference " + fmt(worst, 3) +
            (worst <= 1e-3 ? "" : " at line " + std::to_string(line) + " (strain not computed from this l0?)"));
  }
  // Strain rate against press speed / l0, and against the curve's time column.
  if (t.press_speed) {
    const double from_v = *t.press_speed / t.l0;
    const double rel = std::abs(t.strain_rate / from_v - 1);
    add("strain_rate", rel <= 0.02,
        "strain rate " + fmt(t.strain_rate) + " 1/s, press speed / l0 = " + fmt(from_v) + " 1/s");
  }
  if (t.has_time) {
    // A constant-speed press has one strain rate, which must be the stated one; a press
    // whose speed varies (a sinusoidal or servo press) has a range, which must hold it.
    std::vector<double> rates;
    double t_first = NAN, t_peak = NAN, e_first = 0, e_peak = 0;
    for (std::size_t k = 0; k < t.points.size(); ++k) {
      const MeasuredPoint& p = t.points[k];
      if (p.branch != 0) break;
      if (k == 0) t_first = p.time, e_first = p.strain;
      t_peak = p.time, e_peak = p.strain;
      const MeasuredPoint& q = t.points[k ? k - 1 : 0];
      if (k > 0 && p.time > q.time) rates.push_back((p.strain - q.strain) / (p.time - q.time));
    }
    if (rates.size() >= 3 && t_peak > t_first) {
      std::sort(rates.begin(), rates.end());
      const auto quantile = [&](double f) { return rates[static_cast<std::size_t>(f * (rates.size() - 1))]; };
      const double med = quantile(0.5), lo = quantile(0.1), hi = quantile(0.9);
      const double mean = (e_peak - e_first) / (t_peak - t_first);
      if (lo > 0 && hi / lo <= 1.3) {
        add("time_vs_rate", std::abs(med / t.strain_rate - 1) <= 0.1,
            "median d(strain)/dt on loading " + fmt(med) + " 1/s vs the stated " + fmt(t.strain_rate) + " 1/s");
      } else {
        const bool within = t.strain_rate >= 0.9 * std::min(mean, std::max(lo, 0.0)) && t.strain_rate <= 1.1 * hi;
        add("time_vs_rate", within,
            "the press speed varies along the loading (d(strain)/dt from " + fmt(lo) + " to " + fmt(hi) +
                " 1/s, 10th to 90th percentile; mean " + fmt(mean) + " 1/s); the stated " + fmt(t.strain_rate) +
                " 1/s lies " + (within ? "within" : "outside") + " that range. The model follows the time column");
      }
    }
  }
  // The stop: the press's force limit.
  if (t.force_limit) {
    double peak = 0;
    for (const MeasuredPoint& p : t.points) peak = std::max(peak, p.stress);
    const double limit = *t.force_limit / (M_PI * 0.25 * t.mold_diameter * t.mold_diameter);
    add("force_limit", std::abs(peak / limit - 1) <= 0.05,
        "peak stress " + fmt(peak) + " Pa, the force limit over the mold area gives " + fmt(limit) + " Pa");
  }
}

Dataset read_dataset(const std::string& file, const std::vector<std::string>& overrides) {
  InputMap root = InputMap::load(file, overrides);
  const fs::path base = fs::path(file).parent_path();
  Dataset d;
  d.file = file;
  d.name = root.string("name");
  d.source = root.string("source", "");
  std::set<std::string> names;
  for (InputMap& m : root.map_list("tests")) {
    MeasuredTest t = read_test(m, base);
    if (!names.insert(t.name).second) m.fail("name", "a name no other test has ('" + t.name + "' is repeated)");
    d.tests.push_back(std::move(t));
  }
  FE2DEM_CHECK(!d.tests.empty(), file << ": key 'tests' lists no test");
  if (auto s = root.optional_map("diagnosis")) {
    d.settings = read_diagnosis_settings(*s, base.string());
  } else if (d.has_curves()) {
    root.fail("diagnosis", "a diagnosis block (at least `model: DECK.yaml`) for a dataset with curves");
  }
  root.finish();
  for (const MeasuredTest& t : d.tests) check_consistency(t, d.findings);
  return d;
}

}  // namespace fe2dem
