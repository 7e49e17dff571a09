// SPDX-License-Identifier: MIT
// `fe2dem diagnose DATASET.yaml --out DIR` and `fe2dem synthesize GENERATOR.yaml --out DIR`
// (diagnose/).
#include <iostream>

#include "apps/commands.h"
#include "diagnose/diagnose.h"
#include "diagnose/synthesize.h"

namespace fe2dem::cli {

int diagnose(const std::vector<std::string>& args, const std::string& usage) {
  const JobArgs j = parse_job_args(args, "diagnose", usage);
  DiagnoseOptions opt;
  opt.out = j.out;
  opt.overrides = j.overrides;
  opt.log = j.quiet ? nullptr : &std::cout;
  run_diagnosis(j.input, opt);
  return 0;
}

int synthesize(const std::vector<std::string>& args, const std::string& usage) {
  const JobArgs j = parse_job_args(args, "synthesize", usage);
  synthesize_dataset(j.input, j.out, j.overrides, j.quiet ? nullptr : &std::cout);
  if (!j.quiet) std::cout << "[synthesize] wrote " << j.out << "/dataset.yaml" << std::endl;
  return 0;
}

}  // namespace fe2dem::cli
