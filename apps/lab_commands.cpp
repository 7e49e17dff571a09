// SPDX-License-Identifier: MIT
// `fe2dem mix` (thesis section 2.5: recipe -> DEM parameters, Table 4 check) and
// `fe2dem mold-check` (Table 1: mass conservation in the rigid mold).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "base/error.h"
#include "base/output.h"
#include "lab/mix_design.h"
#include "lab/mold_check.h"

namespace fe2dem::cli {

std::string option_value(const std::vector<std::string>& args, std::size_t& i, const std::string& usage) {
  if (i + 1 >= args.size()) FE2DEM_FAIL("option " << args[i] << " needs a value\n" << usage);
  const std::string& v = args[i + 1];
  if (v.rfind("--", 0) == 0)
    FE2DEM_FAIL("option " << args[i] << " needs a value, not the option '" << v << "'\n" << usage);
  return args[++i];
}

int mix(const std::vector<std::string>& args) {
  std::vector<std::string> recipes;
  std::string table, out;
  const std::string usage = "usage: fe2dem mix RECIPE.yaml... [--table4 TABLE.csv] [--out DIR]";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--table4" || args[i] == "--out") {
      std::string& target = args[i] == "--out" ? out : table;
      target = option_value(args, i, usage);
    } else if (!args[i].empty() && args[i][0] != '-') {
      recipes.push_back(args[i]);
    } else {
      FE2DEM_FAIL("mix: unexpected argument '" << args[i] << "'\n" << usage);
    }
  }
  if (recipes.empty()) FE2DEM_FAIL("mix needs at least one RECIPE.yaml");
  // Everything is read and validated before anything is written.
  std::vector<MixRecipe> rs;
  for (const std::string& f : recipes) rs.push_back(read_recipe(f));
  std::vector<PrintedMixRow> printed;
  if (!table.empty()) printed = read_mix_table(table);

  nlohmann::json mixes = nlohmann::json::array();
  int n_inconsistent = 0;
  std::printf("%-16s %10s %7s %7s %10s %9s %9s %8s %9s %10s\n", "mixture", "rho_solid", "N_est",
              "N", "a_s [mm]", "a [mm]", "d* [mm]", "phi", "p_ref[Pa]", "rate [1/s]");
  for (const MixRecipe& r : rs) {
    const MixDesign d = design_mix(r);
    std::printf("%-16s %10.1f %7.0f %7lld %10.4f %9.4f %9.4f %8.5f %9.4g %10.4g\n", r.name.c_str(),
                d.rho_solid, d.particle_count_estimate, d.particle_count, 1e3 * d.stone_radius,
                1e3 * d.particle_radius, 1e3 * d.delta_star, d.phi, d.p_ref,
                d.strain_rate ? *d.strain_rate : 0.0);
    nlohmann::json j = {{"name", r.name}, {"recipe", r.file}, {"source", r.source},
                        {"total_mass_kg", d.total_mass}, {"solid_volume_m3", d.solid_volume},
                        {"rho_solid_kg_m3", d.rho_solid}, {"stone_volume_m3", d.stone_volume},
                        {"mastic_volume_m3", d.mastic_volume},
                        {"particle_count_estimate", d.particle_count_estimate},
                        {"particle_count", d.particle_count}, {"stone_radius_m", d.stone_radius},
                        {"particle_radius_m", d.particle_radius}, {"delta_star_max_m", d.delta_star},
                        {"phi", d.phi}, {"mold_area_m2", d.mold_area}, {"p_ref_Pa", d.p_ref},
                        {"strain_rate_per_s", d.strain_rate ? nlohmann::json(*d.strain_rate) : nlohmann::json()},
                        {"findings", d.findings}};
    nlohmann::json classes = nlohmann::json::array();
    for (const SieveClassCount& c : d.classes)
      classes.push_back({{"name", c.name}, {"mass_kg", c.mass}, {"count", c.count}});
    j["stone_classes"] = classes;
    for (const std::string& f : d.findings) std::printf("  finding: %s\n", f.c_str());
    const bool listed = std::any_of(printed.begin(), printed.end(),
                                    [&](const PrintedMixRow& p) { return p.mixture == r.name; });
    if (!table.empty() && !listed) std::printf("  table: %s has no row for '%s'\n", table.c_str(), r.name.c_str());
    for (const PrintedMixRow& p : printed) {
      if (p.mixture != r.name) continue;
      const MixTableCheck c = check_mix_row(r, p);
      const bool ok = c.rho_consistent && c.phi_consistent;
      if (!ok) ++n_inconsistent;
      std::printf("  table: rho_solid %g (%s), phi %g (%s)%s%s\n", p.rho_solid,
                  c.rho_consistent ? "ok" : "INCONSISTENT", p.phi,
                  c.phi_consistent ? "ok" : "INCONSISTENT", ok ? "" : "\n  ", c.explanation.c_str());
      const auto interval = [](const std::optional<std::array<double, 2>>& i) {
        return i ? nlohmann::json(*i) : nlohmann::json();
      };
      nlohmann::json ex = nlohmann::json::array(), subs = nlohmann::json::array();
      for (const DensityExplanation& e : c.explanations)
        ex.push_back({{"component", e.component}, {"printed_density_kg_m3", e.printed_density},
                      {"density_for_rho_kg_m3", interval(e.rho_interval)},
                      {"density_for_phi_kg_m3", interval(e.phi_interval)},
                      {"explains_both", e.explains_both}});
      for (const ReferenceSubstitution& s : c.substitutions)
        subs.push_back({{"component", s.component}, {"source", s.source},
                        {"density_kg_m3", s.density}, {"rho_solid_kg_m3", s.rho_solid},
                        {"phi", s.phi}, {"rho_solid_consistent", s.rho_consistent},
                        {"phi_consistent", s.phi_consistent}});
      j["table_check"] = {{"table", table}, {"rho_solid_printed_kg_m3", p.rho_solid},
                          {"phi_printed", p.phi}, {"rho_solid_consistent", c.rho_consistent},
                          {"phi_consistent", c.phi_consistent}, {"density_intervals", ex},
                          {"reference_substitutions", subs},
                          {"explanation", c.explanation}};
    }
    mixes.push_back(j);
  }
  if (!table.empty()) std::printf("%d of %zu mixtures inconsistent with %s\n", n_inconsistent, rs.size(), table.c_str());
  if (!out.empty()) {
    OutputDir dir(out);
    write_json(dir.path("summary.json"), {{"fe2dem_version", FE2DEM_VERSION}, {"mixtures", mixes},
                                          {"n_inconsistent", n_inconsistent}});
    dir.commit();
  }
  return 0;
}

TableArgs parse_table_args(const std::vector<std::string>& args, const std::string& command,
                           const std::string& usage) {
  TableArgs a;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out") {
      a.out = option_value(args, i, usage);
    } else if (!args[i].empty() && args[i][0] != '-' && a.table.empty()) {
      a.table = args[i];
    } else {
      FE2DEM_FAIL(command << ": unexpected argument '" << args[i] << "'\n" << usage);
    }
  }
  if (a.table.empty()) FE2DEM_FAIL(command << " needs TABLE.csv\n" << usage);
  return a;
}

JobArgs parse_job_args(const std::vector<std::string>& args, const std::string& command,
                       const std::string& usage, const std::vector<std::string>& extra) {
  JobArgs j;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&]() { return option_value(args, i, usage); };
    if (a == "--out") {
      j.out = value();
    } else if (a == "--set") {
      j.overrides.push_back(value());
    } else if (a == "--quiet") {
      j.quiet = true;
    } else if (std::find(extra.begin(), extra.end(), a) != extra.end()) {
      j.options[a].push_back(value());
    } else if (!a.empty() && a[0] == '-') {
      FE2DEM_FAIL("unknown option '" << a << "'\n" << usage);
    } else if (j.input.empty()) {
      j.input = a;
    } else {
      FE2DEM_FAIL("unexpected argument '" << a << "'\n" << usage);
    }
  }
  if (j.input.empty() || j.out.empty())
    FE2DEM_FAIL(command << " needs INPUT.yaml and --out DIR\n" << usage);
  return j;
}

int mold_check(const std::vector<std::string>& args) {
  const auto [table, out] =
      parse_table_args(args, "mold-check", "usage: fe2dem mold-check TABLE.csv [--out REPORT.json]");
  const MoldCheck c = check_mold_table(table);
  std::printf("%-26s %9s %9s %9s  %-12s %9s %9s %9s  %s\n", "mixture", "nu0*l0", "nuf*lf",
              "change%", "", "nuf(l)", "C%(l)", "C%(nu)", "printed C% follows");
  nlohmann::json rows = nlohmann::json::array();
  for (const MoldRowCheck& r : c.rows) {
    std::printf("%-26s %9.3f %9.3f %9.3f  %-12s %9.4f %9.2f %9.2f  %s\n", r.row.mixture.c_str(),
                r.row.nu0 * r.row.l0, r.row.nu_final * r.row.l_final, 100 * r.mass_ratio_minus_one,
                r.consistent ? "ok" : "INCONSISTENT", r.nu_final_from_heights,
                r.compaction_from_heights, r.compaction_from_fractions,
                r.printed_compaction_follows.c_str());
    rows.push_back({{"mixture", r.row.mixture}, {"nu_l_change", r.mass_ratio_minus_one},
                    {"rounding_bound", r.rounding_bound}, {"consistent", r.consistent},
                    {"nu_final_from_heights", r.nu_final_from_heights},
                    {"l_final_from_fractions_mm", r.l_final_from_fractions},
                    {"compaction_from_heights_percent", r.compaction_from_heights},
                    {"compaction_from_fractions_percent", r.compaction_from_fractions},
                    {"printed_compaction_follows", r.printed_compaction_follows},
                    {"explanation", r.explanation}});
  }
  std::printf("%d of %zu rows break mass conservation beyond the printed digits\n", c.n_inconsistent, c.rows.size());
  for (const MoldRowCheck& r : c.rows)
    if (!r.consistent) std::printf("  %s: %s\n", r.row.mixture.c_str(), r.explanation.c_str());
  if (!out.empty())
    write_json(out, {{"table", table}, {"n_inconsistent", c.n_inconsistent}, {"rows", rows}});
  return 0;
}

}  // namespace fe2dem::cli
