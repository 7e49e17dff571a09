// SPDX-License-Identifier: MIT
#include "apps/cases.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <thread>

#include "base/clock.h"
#include "base/error.h"
#include "coupling/probe.h"
#include "macro/fe/deck.h"
#include "micro/io/deck.h"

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

}  // namespace

std::vector<CaseRun> run_cases(const std::vector<SweepCase>& cases, const std::string& command,
                               const OutputDir& dir, int jobs, const std::string& tag) {
  fs::create_directories(dir.path("cases"));
  const std::string exe = self_executable();
  const std::size_t n = cases.size();
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  std::map<pid_t, std::pair<std::size_t, clock::time_point>> running;
  std::vector<CaseRun> out(n);
  // A case that waits for another: that case's index. The first case in order that is
  // ready starts next; one whose `after` failed does not run (status -1, as not run).
  std::vector<std::ptrdiff_t> after(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    if (cases[k].after.empty()) continue;
    for (std::size_t j = 0; j < n; ++j)
      if (cases[j].name == cases[k].after) after[k] = std::ptrdiff_t(j);
    FE2DEM_CHECK(after[k] >= 0 && std::size_t(after[k]) != k,
                 "case '" << cases[k].name << "' waits for '" << cases[k].after << "', which is not another case here");
  }
  std::vector<char> started(n, 0), finished(n, 0);
  const std::string cases_dir = dir.path("cases").string();
  std::size_t done = 0;
  while (done < n) {
    std::ptrdiff_t ready = -1;
    if (static_cast<int>(running.size()) < jobs)
      for (std::size_t k = 0; k < n && ready < 0; ++k) {
        if (started[k]) continue;
        const std::ptrdiff_t a = after[k];
        if (a >= 0 && finished[a] && out[a].status != 0) {  // its input failed: not run
          started[k] = finished[k] = 1;
          ++done;
          if (!tag.empty())
            std::printf("[%s] %s not run: '%s' failed\n", tag.c_str(), cases[k].name.c_str(),
                        cases[k].after.c_str());
          continue;
        }
        if (a < 0 || finished[a]) ready = std::ptrdiff_t(k);
      }
    if (ready >= 0) {
      const std::size_t k = std::size_t(ready);
      const SweepCase& c = cases[k];
      std::vector<std::string> argv = {exe, c.command.empty() ? command : c.command, c.deck, "--out",
                                       dir.path("cases/" + c.name).string(), "--quiet"};
      std::vector<std::string> sets = c.overrides;
      for (std::string o : c.late_overrides) {
        for (std::size_t at; (at = o.find("{cases}")) != std::string::npos;) o.replace(at, 7, cases_dir);
        sets.push_back(o);
      }
      for (const std::string& o : sets) {
        argv.push_back("--set");
        argv.push_back(o);
      }
      running[spawn(argv, dir.path("cases/" + c.name + ".log"))] = {k, clock::now()};
      started[k] = 1;
      continue;
    }
    if (done == n) break;
    FE2DEM_CHECK(!running.empty(), "the cases wait for each other in a circle");
    int st = 0;
    const pid_t pid = waitpid(-1, &st, 0);
    FE2DEM_CHECK(pid > 0, "waiting for the child runs failed");
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t k = it->second.first;
    out[k].seconds = seconds_since(it->second.second);
    out[k].status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
    running.erase(it);
    finished[k] = 1;
    ++done;
    if (!tag.empty()) {
      const double el = seconds_since(t0);
      std::printf("[%s] %zu/%zu %s %s (%.1f s)  elapsed %.0f s, ETA %.0f s\n", tag.c_str(), done, n,
                  out[k].status == 0 ? "done" : "FAILED", cases[k].name.c_str(), out[k].seconds, el,
                  el / done * (n - done));
      std::fflush(stdout);
    }
  }
  return out;
}

void validate_cases(const std::vector<SweepCase>& cases, const std::string& command, const std::string& what) {
  for (const SweepCase& c : cases) {
    try {
      const std::string& cmd = c.command.empty() ? command : c.command;
      if (cmd == "macro")
        (void)load_macro_deck(c.deck, c.overrides);
      else if (cmd == "probe")
        (void)load_probe_deck(c.deck, c.overrides);
      else
        (void)load_deck(c.deck, c.overrides);
    } catch (const Error& e) {
      FE2DEM_FAIL(what << ", run '" << c.name << "': " << e.what());
    }
  }
}

int job_count(const std::vector<std::string>* option, int file_jobs, const std::string& command) {
  if (option && !option->empty()) {
    const std::string& v = option->back();
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (end == v.c_str() || *end != '\0' || n < 1 || n > 4096)
      FE2DEM_FAIL(command << ": --jobs '" << v << "': expected a count >= 1");
    return static_cast<int>(n);
  }
  if (file_jobs > 0) return file_jobs;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void require_success(const std::vector<SweepCase>& cases, const std::vector<CaseRun>& runs, const OutputDir& dir,
                     const std::string& what) {
  std::ostringstream os;
  std::size_t failed = 0;
  for (std::size_t k = 0; k < cases.size(); ++k)
    if (runs[k].status != 0) {
      os << "\n  " << cases[k].name << " (exit " << runs[k].status << ", log "
         << dir.path("cases/" + cases[k].name + ".log").string() << ")";
      ++failed;
    }
  if (failed)
    FE2DEM_FAIL(what << ": " << failed << " of " << cases.size() << " runs failed (outputs kept in "
                     << dir.staging().string() << "):" << os.str());
}

}  // namespace fe2dem::cli
