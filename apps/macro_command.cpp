// SPDX-License-Identifier: MIT
// `fe2dem macro INPUT.yaml --out DIR`: the finite-strain FE solver (macro/).
#include <petscsys.h>

#include <cstdlib>
#include <iostream>

#include "apps/commands.h"
#include "macro/fe/deck.h"
#include "macro/fe/petsc_check.h"
#include "macro/fe/run.h"
#include "base/error.h"
#include "base/parallel.h"

namespace fe2dem::cli {

namespace {

/// PETSc (and MPI) for the lifetime of the command.
struct PetscSession {
  PetscSession() {
    if (PetscInitializeNoArguments()) FE2DEM_FAIL("PETSc failed to initialise");
    capture_petsc_errors();
  }
  ~PetscSession() { PetscFinalize(); }
};

/// `--threads N` (N >= 1), or by default the node's hardware threads shared by its ranks.
int threads_option(const JobArgs& j, MPI_Comm comm) {
  if (j.options.count("--threads")) {
    const std::string& v = j.options.at("--threads").back();
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (end == v.c_str() || *end != '\0' || n < 1 || n > 1024)
      FE2DEM_FAIL("--threads " << v << ": expected a whole number of threads from 1 to 1024");
    return int(n);
  }
  MPI_Comm node;
  MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int ranks_on_node = 1;
  MPI_Comm_size(node, &ranks_on_node);
  MPI_Comm_free(&node);
  return default_threads(ranks_on_node);
}

}  // namespace

int macro(const std::vector<std::string>& args, const std::string& usage) {
  const JobArgs j = parse_job_args(args, "macro", usage, {"--restart", "--petsc", "--threads"});
  std::string petsc, restart;
  if (j.options.count("--petsc"))
    for (const std::string& o : j.options.at("--petsc")) petsc += " " + o;
  if (j.options.count("--restart")) restart = j.options.at("--restart").back();
  const MacroDeck deck = load_macro_deck(j.input, j.overrides);  // validated before PETSc starts
  PetscSession session;
  MacroRunOptions opt;
  opt.out = j.out;
  opt.petsc_options = petsc;
  opt.restart = restart;
  opt.log = j.quiet ? nullptr : &std::cout;
  opt.threads = threads_option(j, PETSC_COMM_WORLD);
  run_macro(deck, opt, PETSC_COMM_WORLD);
  return 0;
}

}  // namespace fe2dem::cli
