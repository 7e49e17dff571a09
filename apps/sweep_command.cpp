// SPDX-License-Identifier: MIT
// `fe2dem sweep SWEEP.yaml --out DIR [--jobs N] [--set KEY=VALUE]... [--quiet]`: the cases of
// a parameter sweep, each a `fe2dem dem` child process (several at a time), and the
// table of the collected summary values.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "apps/commands.h"
#include "macro/fe/deck.h"
#include "base/clock.h"
#include "base/error.h"
#include "micro/io/deck.h"
#include "base/output.h"
#include "lab/sweep.h"

extern char** environ;

namespace fe2dem::cli {

namespace {

namespace fs = std::filesystem;

std::string self_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  FE2DEM_CHECK(!ec, "cannot find the fe2dem executable (/proc/self/exe): " << ec.message());
  return p.string();
}

pid_t spawn(const std::vector<std::string>& argv, const fs::path& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0].c_str(), &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  FE2DEM_CHECK(rc == 0, "cannot start '" << argv[0] << "': " << std::strerror(rc));
  return pid;
}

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
  std::vector<std::string> sets;
  int jobs = -1;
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
      const std::string v = value();
      char* end = nullptr;
      jobs = static_cast<int>(std::strtol(v.c_str(), &end, 10));
      if (*end != '\0' || jobs < 1) FE2DEM_FAIL("sweep: --jobs '" << v << "': expected a count >= 1");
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
  // Every case's deck is validated before anything runs.
  for (const SweepCase& c : spec.cases) {
    try {
      if (spec.command == "macro")
        (void)load_macro_deck(c.deck, c.overrides);
      else
        (void)load_deck(c.deck, c.overrides);
    } catch (const Error& e) {
      FE2DEM_FAIL("sweep " << file << ", case '" << c.name << "': " << e.what());
    }
  }
  if (jobs < 0) jobs = spec.jobs > 0 ? spec.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  OutputDir dir(out);
  fs::create_directories(dir.path("cases"));
  const std::string exe = self_executable();
  const std::size_t n = spec.cases.size();
  if (!quiet)
    std::printf("[sweep] %s: %zu cases, %d at a time -> %s\n", file.c_str(), n, jobs, out.c_str());
  std::fflush(stdout);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  std::map<pid_t, std::pair<std::size_t, clock::time_point>> running;
  std::vector<int> status(n, -1);
  std::vector<double> seconds(n, 0);
  std::size_t next = 0, done = 0;
  while (done < n) {
    if (next < n && static_cast<int>(running.size()) < jobs) {
      const SweepCase& c = spec.cases[next];
      std::vector<std::string> argv = {exe, spec.command, c.deck, "--out", dir.path("cases/" + c.name).string(), "--quiet"};
      for (const std::string& o : c.overrides) {
        argv.push_back("--set");
        argv.push_back(o);
      }
      running[spawn(argv, dir.path("cases/" + c.name + ".log"))] = {next, clock::now()};
      ++next;
      continue;
    }
    int st = 0;
    const pid_t pid = waitpid(-1, &st, 0);
    FE2DEM_CHECK(pid > 0, "sweep: waiting for the cases failed");
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t k = it->second.first;
    seconds[k] = seconds_since(it->second.second);
    status[k] = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
    running.erase(it);
    ++done;
    if (!quiet) {
      const double el = seconds_since(t0);
      std::printf("[sweep] %zu/%zu %s %s (%.1f s)  elapsed %.0f s, ETA %.0f s\n", done, n,
                  status[k] == 0 ? "done" : "FAILED", spec.cases[k].name.c_str(), seconds[k], el,
                  el / done * (n - done));
      std::fflush(stdout);
    }
  }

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
    if (status[k] == 0 && sf) summary = nlohmann::json::parse(sf, nullptr, false);
    if (status[k] != 0 || summary.is_discarded() || summary.is_null())
      failed.push_back(c.name + " (exit " + std::to_string(status[k]) + ", log " +
                       dir.path("cases/" + c.name + ".log").string() + ")");
    for (const auto& [col, path] : spec.collect) values[col] = summary.is_object() ? summary_value(summary, path) : nlohmann::json();
    csv << c.name;
    for (const std::string& p : param_cols) csv << "," << csv_field(c.parameters[p]);
    for (const auto& [col, path] : spec.collect) csv << "," << csv_field(values[col]);
    csv << "," << seconds[k] << "\n";
    cases.push_back({{"name", c.name}, {"deck", c.deck}, {"parameters", c.parameters},
                     {"overrides", c.overrides}, {"exit_status", status[k]}, {"elapsed_s", seconds[k]},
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
