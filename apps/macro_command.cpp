// SPDX-License-Identifier: MIT
// `fe2dem macro INPUT.yaml --out DIR`: the finite-strain FE solver (macro/).
#include <petscsys.h>

#include <iostream>

#include "apps/commands.h"
#include "macro/fe/deck.h"
#include "macro/fe/run.h"
#include "micro/base/error.h"

namespace fe2dem::cli {

namespace {

/// PETSc (and MPI) for the lifetime of the command.
struct PetscSession {
  PetscSession() {
    if (PetscInitializeNoArguments()) FE2DEM_FAIL("PETSc failed to initialise");
  }
  ~PetscSession() { PetscFinalize(); }
};

}  // namespace

int macro(const std::vector<std::string>& args, const std::string& usage) {
  std::string input, out, petsc, restart;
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
    } else if (a == "--restart") {
      restart = value("--restart");
    } else if (a == "--petsc") {
      petsc += " " + value("--petsc");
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
  if (input.empty() || out.empty()) FE2DEM_FAIL("macro needs INPUT.yaml and --out DIR\n" << usage);
  const MacroDeck deck = load_macro_deck(input, overrides);  // validated before PETSc starts
  PetscSession session;
  MacroRunOptions opt;
  opt.out = out;
  opt.petsc_options = petsc;
  opt.restart = restart;
  opt.log = quiet ? nullptr : &std::cout;
  run_macro(deck, opt, PETSC_COMM_WORLD);
  return 0;
}

}  // namespace fe2dem::cli
