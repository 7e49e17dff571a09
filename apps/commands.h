// SPDX-License-Identifier: MIT
#pragma once
// The subcommands of the fe2dem binary besides `dem` (apps/fe2dem.cpp holds main()).
#include <string>
#include <vector>

namespace fe2dem::cli {

/// The arguments of a table check, `COMMAND TABLE.csv [--out REPORT.json]`; throws
/// fe2dem::Error with `usage` on anything else.
struct TableArgs {
  std::string table, out;
};
TableArgs parse_table_args(const std::vector<std::string>& args, const std::string& command,
                           const std::string& usage);

/// `fe2dem mix RECIPE.yaml... [--table4 TABLE.csv] [--out DIR]`
int mix(const std::vector<std::string>& args);
/// `fe2dem sweep SWEEP.yaml --out DIR [--jobs N] [--set KEY=VALUE]... [--quiet]`
int sweep(const std::vector<std::string>& args);
/// `fe2dem macro INPUT.yaml --out DIR [--restart CHECKPOINT.h5] [--set KEY=VALUE]... [--petsc OPTIONS] [--quiet]`
int macro(const std::vector<std::string>& args, const std::string& usage);
/// `fe2dem probe INPUT.yaml --out DIR [--set KEY=VALUE]... [--quiet]`
int probe(const std::vector<std::string>& args, const std::string& usage);
/// `fe2dem mold-check TABLE.csv [--out REPORT.json]`
int mold_check(const std::vector<std::string>& args);

}  // namespace fe2dem::cli
