// SPDX-License-Identifier: MIT
// `fe2dem probe INPUT.yaml --out DIR`: one material point (a DEM RVE or any registered
// material) along a deformation path (coupling/); the yield point of each stress segment
// (lab/yield_surface.h) printed and in DIR/yield_points.csv.
#include <mpi.h>

#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "apps/commands.h"
#include "base/csv_table.h"
#include "base/error.h"
#include "base/format.h"
#include "base/output.h"
#include "coupling/probe.h"
#include "lab/yield_surface.h"

namespace fe2dem::cli {

namespace {

/// Per `kind: stress` segment: its bilinear yield point and the plastic flow past it.
void stress_segments_yield(const ProbeDeck& deck, const std::filesystem::path& out, bool quiet) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "segment,target_p_Pa,target_q_Pa,found,p_Pa,q_Pa,compliance_ratio,flow_p_Pa,flow_q_Pa,flow_angle_deg\n";
  std::optional<CsvTable> t;
  for (std::size_t i = 0; i < deck.path.segments.size(); ++i) {
    const ProbeSegment& seg = deck.path.segments[i];
    if (seg.kind != "stress") continue;
    if (!t) t = CsvTable::read((out / "probe.csv").string());
    const YieldPoint y = bilinear_yield_point(probe_curve(*t, int(i) + 1));
    const double angle = flow_angle(y);
    csv << i + 1 << "," << seg.p << "," << seg.q << "," << (y.found ? 1 : 0) << "," << y.p << "," << y.q << ","
        << y.compliance_ratio << "," << y.flow_p << "," << y.flow_q << "," << angle << "\n";
    if (quiet) continue;
    if (y.found)
      std::printf("[probe] segment %zu (stress): yield at (p, q) = (%s, %s) Pa, slope x %.3g past it; plastic flow "
                  "at %.1f deg from eps_v (eps_q = %.3g eps_v) at (%s, %s) Pa\n",
                  i + 1, format_number(y.p, 4).c_str(), format_number(y.q, 4).c_str(), y.compliance_ratio, angle,
                  y.plastic_q / y.plastic_v, format_number(y.flow_p, 4).c_str(), format_number(y.flow_q, 4).c_str());
    else
      std::printf("[probe] segment %zu (stress): no yield point (%s)\n", i + 1, y.why.c_str());
  }
  if (t) write_text_atomically(out / "yield_points.csv", csv.str());
}

}  // namespace

int probe(const std::vector<std::string>& args, const std::string& usage) {
  const JobArgs j = parse_job_args(args, "probe", usage);
  const ProbeDeck deck = load_probe_deck(j.input, j.overrides);
  // A material's prototypes are made on MPI_COMM_SELF (a dem_rve material prepares its sample).
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) MPI_Init(nullptr, nullptr);
  run_probe(deck, j.out, j.quiet ? nullptr : &std::cout);
  stress_segments_yield(deck, j.out, j.quiet);
  if (!initialised) MPI_Finalize();
  return 0;
}

}  // namespace fe2dem::cli
