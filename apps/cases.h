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

/// Runs `fe2dem COMMAND DECK --out DIR/cases/NAME --quiet --set ...` for every case, `jobs`
/// at a time, each logging to DIR/cases/NAME.log; prints a progress line per finished case
/// prefixed by `[tag]` unless `tag` is empty.
std::vector<CaseRun> run_cases(const std::vector<SweepCase>& cases, const std::string& command,
                               const OutputDir& dir, int jobs, const std::string& tag);

}  // namespace fe2dem::cli
