// SPDX-License-Identifier: MIT
// `fe2dem probe INPUT.yaml --out DIR`: one material point (a DEM RVE or any registered
// material) along a deformation path (coupling/).
#include <mpi.h>

#include <iostream>

#include "apps/commands.h"
#include "coupling/probe.h"
#include "base/error.h"

namespace fe2dem::cli {

int probe(const std::vector<std::string>& args, const std::string& usage) {
  const JobArgs j = parse_job_args(args, "probe", usage);
  const ProbeDeck deck = load_probe_deck(j.input, j.overrides);
  // A material's prototypes are made on MPI_COMM_SELF (a dem_rve material prepares its sample).
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) MPI_Init(nullptr, nullptr);
  run_probe(deck, j.out, j.quiet ? nullptr : &std::cout);
  if (!initialised) MPI_Finalize();
  return 0;
}

}  // namespace fe2dem::cli
