// SPDX-License-Identifier: MIT
#pragma once
// Runs of `fe2dem` subcommands as child processes, several at a time: the cases of a sweep
// and the virtual tests of a calibration. Every case is a sequential run, so the results
// do not depend on how many run at once.
#include <string>
#include <vector>

#include "base/output.h"
#include "lab/sweep.h"

namespace fe2dem::cli {

struct CaseRun {
  int status = -1;      ///< exit status (128 + signal when killed)
  double seconds = 0;   ///< wall time
};

/// Runs `fe2dem COMMAND DECK --out DIR/cases/NAME --quiet --set ...` for every case (its own
/// command where it names one; its overrides, then its late overrides), `jobs` at a time,
/// each logging to DIR/cases/NAME.log; the first case in order whose `after` has succeeded
/// starts next, and a case whose `after` failed is not run (status -1). Prints a progress
/// line per finished case prefixed by `[tag]` unless `tag` is empty.
std::vector<CaseRun> run_cases(const std::vector<SweepCase>& cases, const std::string& command,
                               const OutputDir& dir, int jobs, const std::string& tag);

/// Loads every case's deck (as its command's deck: dem, macro or probe) before anything runs;
/// throws fe2dem::Error prefixed by `what` and the case's name on the first bad one.
void validate_cases(const std::vector<SweepCase>& cases, const std::string& command, const std::string& what);

/// The number of runs at a time: --jobs VALUE (a count >= 1) when given, else the input
/// file's `jobs` when > 0, else the number of cores. Throws naming `command` on a bad value.
int job_count(const std::vector<std::string>* option, int file_jobs, const std::string& command);

/// Throws fe2dem::Error listing the runs that failed, with their logs, unless all
/// succeeded; the outputs stay in the staging folder.
void require_success(const std::vector<SweepCase>& cases, const std::vector<CaseRun>& runs, const OutputDir& dir,
                     const std::string& what);

}  // namespace fe2dem::cli
