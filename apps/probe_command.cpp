// SPDX-License-Identifier: MIT
// `fe2dem probe INPUT.yaml --out DIR`: one DEM RVE along a deformation path (coupling/).
#include <iostream>

#include "apps/commands.h"
#include "coupling/probe.h"
#include "micro/base/error.h"

namespace fe2dem::cli {

int probe(const std::vector<std::string>& args, const std::string& usage) {
  std::string input, out;
  std::vector<std::string> overrides;
  bool quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&](const char* flag) -> std::string {
      if (i + 1 >= args.size()) FE2DEM_FAIL("option " << flag << " needs a value\n" << usage);
      return args[++i];
    };
    if (a == "--out") {
      out = value("--out");
    } else if (a == "--set") {
      overrides.push_back(value("--set"));
    } else if (a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      FE2DEM_FAIL("unknown option '" << a << "'\n" << usage);
    } else if (input.empty()) {
      input = a;
    } else {
      FE2DEM_FAIL("unexpected argument '" << a << "'\n" << usage);
    }
  }
  if (input.empty() || out.empty()) FE2DEM_FAIL("probe needs INPUT.yaml and --out DIR\n" << usage);
  const ProbeDeck deck = load_probe_deck(input, overrides);
  run_probe(deck, out, quiet ? nullptr : &std::cout);
  return 0;
}

}  // namespace fe2dem::cli
