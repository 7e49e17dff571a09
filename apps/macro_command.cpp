// SPDX-License-Identifier: MIT
// `fe2dem macro INPUT.yaml --out DIR`: the finite-strain FE solver (macro/).
#include <petscsys.h>

#include <iostream>

#include "apps/commands.h"
#include "macro/fe/deck.h"
#include "macro/fe/petsc_check.h"
#include "macro/fe/run.h"
#include "base/error.h"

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

}  // namespace

int macro(const std::vector<std::string>& args, const std::string& usage) {
  const JobArgs j = parse_job_args(args, "macro", usage, {"--restart", "--petsc"});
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
  run_macro(deck, opt, PETSC_COMM_WORLD);
  return 0;
}

}  // namespace fe2dem::cli
