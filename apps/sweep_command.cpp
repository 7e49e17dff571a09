// SPDX-License-Identifier: MIT
// `fe2dem sweep SWEEP.yaml --out DIR [--jobs N] [--set KEY=VALUE]... [--quiet]`: the cases of
// a parameter sweep, each a `fe2dem dem` child process (several at a time, apps/cases.h),
// and the table of the collected summary values.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/cases.h"
#include "apps/commands.h"
#include "base/clock.h"
#include "base/error.h"
#include "base/output.h"
#include "lab/sweep.h"

namespace fe2dem::cli {

namespace {

namespace fs = std::filesystem;

std::string csv_field(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  std::ostringstream os;
  os.precision(10);
  if (v.is_number()) os << v.get<double>(); else os << v.dump();
  return os.str();
}

}  // namespace

int sweep(const std::vector<std::string>& args) {
  std::string file, out;
  std::vector<std::string> sets, jobs_option;
  bool quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const auto value = [&]() {
      return option_value(args, i, "usage: fe2dem sweep SWEEP.yaml --out DIR [--jobs N] [--set KEY=VALUE]... [--quiet]");
    };
    if (args[i] == "--out") {
      out = value();
    } else if (args[i] == "--set") {
      sets.push_back(value());
    } else if (args[i] == "--jobs") {
      jobs_option.push_back(value());
    } else if (args[i] == "--quiet") {
      quiet = true;
    } else if (!args[i].empty() && args[i][0] != '-' && file.empty()) {
      file = args[i];
    } else {
      FE2DEM_FAIL("sweep: unexpected argument '" << args[i]
                  << "'\nusage: fe2dem sweep SWEEP.yaml --out DIR [--jobs N] [--set KEY=VALUE]... [--quiet]");
    }
  }
  if (file.empty() || out.empty()) FE2DEM_FAIL("sweep needs SWEEP.yaml and --out DIR");
  const SweepSpec spec = read_sweep(file, sets);
  validate_cases(spec.cases, spec.command, "sweep " + file);
  const int jobs = job_count(&jobs_option, spec.jobs, "sweep");

  OutputDir dir(out);
  const std::size_t n = spec.cases.size();
  if (!quiet)
    std::printf("[sweep] %s: %zu cases, %d at a time -> %s\n", file.c_str(), n, jobs, out.c_str());
  std::fflush(stdout);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<CaseRun> runs = run_cases(spec.cases, spec.command, dir, jobs, quiet ? "" : "sweep");

  // The table: one row per case, its grid point and the collected values.
  std::vector<std::string> param_cols;
  for (const auto& [k, v] : spec.cases.front().parameters.items()) param_cols.push_back(k);
  nlohmann::json cases = nlohmann::json::array();
  std::ofstream csv(dir.path("sweep.csv"));
  csv << "case";
  for (const std::string& p : param_cols) csv << "," << p;
  for (const auto& [col, path] : spec.collect) csv << "," << col;
  csv << ",elapsed_s\n";
  std::vector<std::string> failed;
  for (std::size_t k = 0; k < n; ++k) {
    const SweepCase& c = spec.cases[k];
    nlohmann::json values = nlohmann::json::object();
    nlohmann::json summary;
    std::ifstream sf(dir.path("cases/" + c.name + "/summary.json"));
    if (runs[k].status == 0 && sf) summary = nlohmann::json::parse(sf, nullptr, false);
    if (runs[k].status != 0 || summary.is_discarded() || summary.is_null())
      failed.push_back(c.name + " (exit " + std::to_string(runs[k].status) + ", log " +
                       dir.path("cases/" + c.name + ".log").string() + ")");
    for (const auto& [col, path] : spec.collect) values[col] = summary.is_object() ? summary_value(summary, path) : nlohmann::json();
    csv << c.name;
    for (const std::string& p : param_cols) csv << "," << csv_field(c.parameters[p]);
    for (const auto& [col, path] : spec.collect) csv << "," << csv_field(values[col]);
    csv << "," << runs[k].seconds << "\n";
    cases.push_back({{"name", c.name}, {"deck", c.deck}, {"parameters", c.parameters},
                     {"overrides", c.overrides}, {"exit_status", runs[k].status}, {"elapsed_s", runs[k].seconds},
                     {"values", values}});
  }
  csv.close();
  nlohmann::json collect = nlohmann::json::object();
  for (const auto& [col, path] : spec.collect) collect[col] = path;
  write_json(dir.path("summary.json"),
             {{"fe2dem_version", FE2DEM_VERSION}, {"sweep_file", file}, {"jobs", jobs},
              {"elapsed_s", seconds_since(t0)},
              {"collect", collect}, {"plot", spec.plot}, {"cases", cases}});
  if (!failed.empty()) {
    std::ostringstream os;
    for (const std::string& f : failed) os << "\n  " << f;
    FE2DEM_FAIL("sweep " << file << ": " << failed.size() << " of " << n << " cases failed (outputs kept in "
                         << dir.staging().string() << "):" << os.str());
  }
  dir.commit();
  if (!quiet) std::printf("[sweep] table %s/sweep.csv\n", out.c_str());
  return 0;
}

}  // namespace fe2dem::cli
