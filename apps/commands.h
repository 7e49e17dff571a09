// SPDX-License-Identifier: MIT
#pragma once
// The subcommands of the fe2dem binary besides `dem` (apps/fe2dem.cpp holds main()).
#include <map>
#include <string>
#include <vector>

namespace fe2dem::cli {

/// The value of option args[i] (args[i + 1], and i moves onto it); throws fe2dem::Error
/// with `usage` when there is none or when it is another option (`--out --quiet` would
/// otherwise write into ./--quiet).
std::string option_value(const std::vector<std::string>& args, std::size_t& i, const std::string& usage);

/// The arguments of a table check, `COMMAND TABLE.csv [--out REPORT.json]`; throws
/// fe2dem::Error with `usage` on anything else.
struct TableArgs {
  std::string table, out;
};
TableArgs parse_table_args(const std::vector<std::string>& args, const std::string& command,
                           const std::string& usage);

/// The arguments of a job, `COMMAND INPUT.yaml --out DIR [--set KEY=VALUE]... [--quiet]`
/// plus the value-taking options named in `extra` (e.g. --restart, --petsc; each keeps every
/// value given, in order); throws fe2dem::Error with `usage` on anything else.
struct JobArgs {
  std::string input, out;
  std::vector<std::string> overrides;
  bool quiet = false;
  std::map<std::string, std::vector<std::string>> options;
};
JobArgs parse_job_args(const std::vector<std::string>& args, const std::string& command,
                       const std::string& usage, const std::vector<std::string>& extra = {});

/// `fe2dem mix RECIPE.yaml... [--table4 TABLE.csv] [--out DIR]`
int mix(const std::vector<std::string>& args);
/// `fe2dem sweep SWEEP.yaml --out DIR [--jobs N] [--set KEY=VALUE]... [--quiet]`
int sweep(const std::vector<std::string>& args);
/// `fe2dem calibrate CALIBRATION.yaml --out DIR [--jobs N] [--set KEY=VALUE]... [--quiet]`
int calibrate(const std::vector<std::string>& args);
/// `fe2dem compare STUDY.yaml --out DIR [--jobs N] [--set KEY=VALUE]... [--quiet]`
int compare(const std::vector<std::string>& args);
/// `fe2dem macro INPUT.yaml --out DIR [--restart CHECKPOINT.h5] [--set KEY=VALUE]... [--petsc OPTIONS] [--threads N] [--quiet]`
int macro(const std::vector<std::string>& args, const std::string& usage);
/// `fe2dem probe INPUT.yaml --out DIR [--set KEY=VALUE]... [--quiet]`
int probe(const std::vector<std::string>& args, const std::string& usage);
/// `fe2dem diagnose DATASET.yaml --out DIR [--set KEY=VALUE]... [--quiet]`
int diagnose(const std::vector<std::string>& args, const std::string& usage);
/// `fe2dem synthesize GENERATOR.yaml --out DIR [--set KEY=VALUE]... [--quiet]`
int synthesize(const std::vector<std::string>& args, const std::string& usage);
/// `fe2dem mold-check TABLE.csv [--out REPORT.json]`
int mold_check(const std::vector<std::string>& args);

}  // namespace fe2dem::cli
