// SPDX-License-Identifier: MIT
#include "lab/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "base/csv_table.h"
#include "base/error.h"
#include "base/format.h"
#include "base/input.h"

namespace fe2dem {

namespace {

std::size_t peak_index(const Curve& c) {
  return static_cast<std::size_t>(std::max_element(c.strain.begin(), c.strain.end()) - c.strain.begin());
}

/// The stress at strain e on the loading branch (rows 0..peak), NaN outside it.
double loading_stress(const Curve& c, std::size_t peak, double e) {
  for (std::size_t i = 1; i <= peak; ++i) {
    const double a = c.strain[i - 1], b = c.strain[i];
    if (a <= e && e <= b) return b > a ? c.stress[i - 1] + (c.stress[i] - c.stress[i - 1]) * (e - a) / (b - a) : c.stress[i];
  }
  return c.strain.empty() || e != c.strain[0] ? NAN : c.stress[0];
}

nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

}  // namespace

Curve read_curve(const std::filesystem::path& csv, const CurveSpec& spec) {
  const CsvTable t = CsvTable::read(csv.string());
  const int ce = t.column(spec.strain);
  std::vector<int> cs;
  for (const std::string& s : spec.stress) cs.push_back(t.column(s));
  const int cw = spec.where_column.empty() ? -1 : t.column(spec.where_column);
  const int cp = spec.pressure.empty() ? -1 : t.column(spec.pressure);
  Curve c;
  double e_first = NAN;
  for (const auto& r : t.rows()) {
    if (cw >= 0) {
      const double w = std::strtod(t.cell(r, cw).c_str(), nullptr);
      if (spec.where_from ? !(w >= spec.where_value) : w != spec.where_value) continue;
    }
    double e = spec.strain_scale * std::strtod(t.cell(r, ce).c_str(), nullptr);
    if (spec.rebase) {
      if (std::isnan(e_first)) e_first = e;
      e = 1 - (1 - e) / (1 - e_first);
    }
    double s = 0;
    for (int k : cs) s += std::strtod(t.cell(r, k).c_str(), nullptr);
    s *= spec.scale / double(cs.size());
    const double p = cp >= 0 ? std::strtod(t.cell(r, cp).c_str(), nullptr) : 0.0;
    if (!std::isfinite(e) || !std::isfinite(s) || !std::isfinite(p)) continue;
    c.strain.push_back(e);
    c.stress.push_back(s);
    if (cp >= 0) c.pressure.push_back(p);
  }
  FE2DEM_CHECK(c.strain.size() >= 2, csv.string() << ": fewer than 2 rows with a finite " << spec.strain << " and stress"
                                                 << (cw >= 0 ? " where " + spec.where_column +
                                                                   (spec.where_from ? " >= " : " = ") +
                                                                   format_number(spec.where_value, 6)
                                                             : std::string()));
  return c;
}

nlohmann::json compare_curves(const std::vector<std::string>& names, const std::vector<Curve>& curves,
                              std::size_t reference, const std::vector<double>& strains) {
  FE2DEM_CHECK(reference < curves.size() && names.size() == curves.size(), "compare: no reference model");
  const Curve& ref = curves[reference];
  const std::size_t rpk = peak_index(ref);
  const double ref_peak_stress = *std::max_element(ref.stress.begin(), ref.stress.begin() + rpk + 1);
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t m = 0; m < curves.size(); ++m) {
    const Curve& c = curves[m];
    const std::size_t pk = peak_index(c);
    const double peak = *std::max_element(c.stress.begin(), c.stress.begin() + pk + 1);
    nlohmann::json j = {{"name", names[m]}, {"strain_max", c.strain[pk]}, {"stress_peak_Pa", peak}};
    if (!c.pressure.empty()) j["stress_over_pressure_at_strain_max"] = number(c.stress[pk] / c.pressure[pk]);
    nlohmann::json at = nlohmann::json::array(), rel = nlohmann::json::array();
    for (double e : strains) {
      const double s = loading_stress(c, pk, e), r = loading_stress(ref, rpk, e);
      at.push_back(number(s));
      rel.push_back(number(s / r - 1));
    }
    j["stress_at_strains_Pa"] = at;
    j["relative_to_reference_at_strains"] = rel;
    // Residual strain: the first unloading record at or below 1e-3 of the peak stress.
    double residual = NAN;
    for (std::size_t i = pk + 1; i < c.strain.size(); ++i)
      if (c.stress[i] <= 1e-3 * peak) {
        const double a = c.stress[i - 1], b = c.stress[i], t = 1e-3 * peak;
        residual = a > b ? c.strain[i - 1] + (c.strain[i] - c.strain[i - 1]) * (a - t) / (a - b) : c.strain[i];
        break;
      }
    j["residual_strain"] = number(residual);
    // Against the reference at its loading records.
    double s2 = 0, l2 = 0;
    int n = 0, nl = 0;
    for (std::size_t i = 0; i <= rpk; ++i) {
      const double s = loading_stress(c, pk, ref.strain[i]);
      if (!std::isfinite(s)) continue;
      s2 += (s - ref.stress[i]) * (s - ref.stress[i]);
      ++n;
      if (s > 1e-3 * peak && ref.stress[i] > 1e-3 * ref_peak_stress) {
        const double l = std::log(s / ref.stress[i]);
        l2 += l * l;
        ++nl;
      }
    }
    j["rms_over_reference_peak"] = number(n ? std::sqrt(s2 / n) / ref_peak_stress : NAN);
    j["rms_log_ratio"] = number(nl ? std::sqrt(l2 / nl) : NAN);
    j["records_compared"] = n;
    out.push_back(j);
  }
  return out;
}

std::vector<std::size_t> turning_points(const std::vector<double>& s, double tol) {
  std::vector<std::size_t> tp = {0};
  std::size_t ext = 0;
  int dir = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (dir == 0) {
      if (std::abs(s[i] - s[0]) > tol) dir = s[i] > s[0] ? 1 : -1, ext = i;
    } else if (dir * (s[i] - s[ext]) >= 0) {
      ext = i;
    } else if (dir * (s[ext] - s[i]) > tol) {
      tp.push_back(ext);
      dir = -dir;
      ext = i;
    }
  }
  if (tp.back() != s.size() - 1) tp.push_back(s.size() - 1);
  return tp;
}

namespace {

/// The strain where the stress first reaches `stress` on rows a..b (in either direction).
double strain_at_stress(const Curve& c, std::size_t a, std::size_t b, double stress) {
  for (std::size_t i = a + 1; i <= b; ++i) {
    const double s0 = c.stress[i - 1], s1 = c.stress[i];
    if ((s0 - stress) * (s1 - stress) <= 0)
      return s1 != s0 ? c.strain[i - 1] + (c.strain[i] - c.strain[i - 1]) * (stress - s0) / (s1 - s0) : c.strain[i];
  }
  return NAN;
}

/// The integral of stress d strain over rows a..b, stopped where the stress reaches `stop`
/// (when it does).
double work(const Curve& c, std::size_t a, std::size_t b, double stop) {
  double w = 0;
  for (std::size_t i = a + 1; i <= b; ++i) {
    const double s0 = c.stress[i - 1], s1 = c.stress[i];
    if ((s0 - stop) * (s1 - stop) <= 0 && s1 != s0) {
      const double e = c.strain[i - 1] + (c.strain[i] - c.strain[i - 1]) * (stop - s0) / (s1 - s0);
      return w + 0.5 * (s0 + stop) * (e - c.strain[i - 1]);
    }
    w += 0.5 * (s0 + s1) * (c.strain[i] - c.strain[i - 1]);
  }
  return w;
}

}  // namespace

nlohmann::json compare_cycles(const std::vector<std::string>& names, const std::vector<Curve>& curves,
                              std::size_t reference, double reversal) {
  FE2DEM_CHECK(reference < curves.size() && names.size() == curves.size(), "compare: no reference model");
  std::vector<std::vector<std::size_t>> tps;
  std::vector<double> tols;
  for (const Curve& c : curves) {
    const auto [lo, hi] = std::minmax_element(c.stress.begin(), c.stress.end());
    tols.push_back(reversal * (*hi - *lo));
    tps.push_back(turning_points(c.stress, tols.back()));
  }
  const Curve& ref = curves[reference];
  const std::vector<std::size_t>& rtp = tps[reference];
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t m = 0; m < curves.size(); ++m) {
    const Curve& c = curves[m];
    const std::vector<std::size_t>& tp = tps[m];
    nlohmann::json branches = nlohmann::json::array();
    for (std::size_t b = 0; b + 1 < tp.size(); ++b) {
      const std::size_t i0 = tp[b], i1 = tp[b + 1];
      const double de = c.strain[i1] - c.strain[i0], ds = c.stress[i1] - c.stress[i0];
      nlohmann::json j = {{"branch", b + 1},
                          {"direction", ds >= 0 ? "loading" : "unloading"},
                          {"stress_from_Pa", c.stress[i0]},
                          {"stress_to_Pa", c.stress[i1]},
                          {"strain_from", c.strain[i0]},
                          {"strain_to", c.strain[i1]},
                          {"strain_change", de},
                          {"secant_modulus_Pa", number(ds / de)}};
      // A loop: this reloading after an unloading, back to the stress the unloading left
      // (within the reversal tolerance), cut there or at its own end if that is lower. A
      // reloading well beyond it is no loop: records straddling the old peak would put the
      // yield on the chord.
      nlohmann::json loop_work = nullptr, ratchet = nullptr;
      if (b >= 1 && ds > 0 && c.stress[i0] < c.stress[tp[b - 1]] &&
          std::abs(c.stress[i1] - c.stress[tp[b - 1]]) <= tols[m]) {
        const double cut = std::min(c.stress[tp[b - 1]], c.stress[i1]);
        const double e_back = strain_at_stress(c, i0, i1, cut);
        loop_work = work(c, tp[b - 1], i0, NAN) + work(c, i0, i1, cut);
        ratchet = e_back - c.strain[tp[b - 1]];
      }
      j["loop_work_J_per_m3"] = loop_work;
      j["ratchet_strain"] = ratchet;
      // Against the reference's branch of the same number.
      nlohmann::json rel = nullptr, shape = nullptr;
      if (b + 1 < rtp.size()) {
        const std::size_t r0 = rtp[b], r1 = rtp[b + 1];
        const double rde = ref.strain[r1] - ref.strain[r0];
        rel = number(de / rde - 1);
        double s2 = 0;
        int n = 0;
        for (std::size_t i = r0; i <= r1; ++i) {
          const double e = strain_at_stress(c, i0, i1, ref.stress[i]);
          if (!std::isfinite(e)) continue;
          const double d = (e - c.strain[i0]) - (ref.strain[i] - ref.strain[r0]);
          s2 += d * d;
          ++n;
        }
        if (n > 0) shape = number(std::sqrt(s2 / n) / std::abs(rde));
      }
      j["strain_change_vs_reference"] = rel;
      j["rms_shape_over_reference_change"] = shape;
      branches.push_back(j);
    }
    out.push_back({{"name", names[m]}, {"turning_rows", tp}, {"branches", branches}});
  }
  return out;
}

ComparisonSpec read_comparison(const std::string& file, const std::vector<std::string>& overrides) {
  namespace fs = std::filesystem;
  InputMap root = InputMap::load(file, overrides);
  ComparisonSpec spec;
  spec.file = file;
  spec.title = root.string("title");
  spec.x_label = root.string("x_label", "strain");
  const std::string reference = root.string("reference");
  if (root.has("strains"))
    for (const std::string& t : root.strings("strains")) {
      char* end = nullptr;
      const double e = std::strtod(t.c_str(), &end);
      if (end == t.c_str() || *end != '\0' || !std::isfinite(e)) root.fail("strains", "a list of strains (numbers)");
      spec.strains.push_back(e);
    }
  if (auto cy = root.optional_map("cycles")) {
    spec.cycles_reversal = cy->number("reversal", dims::none, Range::open(0, 1), 0.05);
    cy->finish();
  }
  const std::vector<std::string> common = root.has("set") ? root.strings("set") : std::vector<std::string>{};
  spec.jobs = static_cast<int>(root.integer("jobs", 0, 1024, 0));
  const fs::path base = fs::path(file).parent_path();
  bool found = false;
  for (InputMap& m : root.map_list("models")) {
    ComparisonModel cm;
    cm.name = m.string("name");
    if (cm.name.empty() || cm.name.find(',') != std::string::npos)
      m.fail("name", "a non-empty name without commas (it labels the rows of comparison.csv)");
    for (const ComparisonModel& o : spec.models)
      if (o.name == cm.name) m.fail("name", "a name no other model has ('" + cm.name + "' is used twice)");
    cm.run.command = m.choice("command", {"dem", "macro", "probe"}, "macro");
    cm.run.deck = deck_path(m, base);
    cm.run.overrides = m.has("set") ? m.strings("set") : std::vector<std::string>{};
    cm.run.overrides.insert(cm.run.overrides.end(), common.begin(), common.end());
    cm.run.name = std::to_string(spec.models.size() + 1) + "_" + folder_safe(cm.name);
    cm.run.parameters["model"] = cm.name;
    InputMap c = m.map("curve");
    cm.curve.file = c.string("file");
    cm.curve.strain = c.string("strain");
    cm.curve.stress = c.is_scalar("stress") ? std::vector<std::string>{c.string("stress")} : c.strings("stress");
    cm.curve.scale = c.number("scale", dims::none, Range::any(), 1.0);
    cm.curve.strain_scale = c.number("strain_scale", dims::none, Range::any(), 1.0);
    cm.curve.pressure = c.string("pressure", "");
    if (cm.curve.strain_scale == 0) c.fail("strain_scale", "a non-zero factor");
    if (auto w = c.optional_map("where")) {
      cm.curve.where_column = w->string("column");
      cm.curve.where_from = w->one_of({"value", "from"}) == "from";
      cm.curve.where_value = w->number(cm.curve.where_from ? "from" : "value", dims::none);
      w->finish();
    }
    cm.curve.rebase = c.boolean("rebase", false);
    c.finish();
    m.finish();
    if (cm.name == reference) {
      spec.reference = spec.models.size();
      found = true;
    }
    spec.models.push_back(cm);
  }
  if (!found) root.fail("reference", "the name of one of the models");
  root.finish();
  return spec;
}

}  // namespace fe2dem
