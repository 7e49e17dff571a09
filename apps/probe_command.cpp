// SPDX-License-Identifier: MIT
// `fe2dem probe INPUT.yaml --out DIR`: one DEM RVE along a deformation path (coupling/).
#include <iostream>

#include "apps/commands.h"
#include "coupling/probe.h"
#include "base/error.h"

namespace fe2dem::cli {

int probe(const std::vector<std::string>& args, const std::string& usage) {
  const JobArgs j = parse_job_args(args, "probe", usage);
  const ProbeDeck deck = load_probe_deck(j.input, j.overrides);
  run_probe(deck, j.out, j.quiet ? nullptr : &std::cout);
  return 0;
}

}  // namespace fe2dem::cli
