// SPDX-License-Identifier: MIT
#include "coupling/dem_rve_material.h"

#include "base/error.h"
#include "micro/io/checkpoint.h"

namespace fe2dem {

Prototypes DemRveMaterial::make_prototypes(MPI_Comm comm, std::ostream* log) const {
  as_read_.clear();
  std::vector<System> samples = prepare_rve_samples(spec_, comm, log, &as_read_);
  Prototypes p;
  for (System& s : samples) p.push_back(std::make_unique<DemRve>(std::move(s), spec_.settings));
  return p;
}

void DemRveMaterial::write_outputs(const Prototypes& p, const std::filesystem::path& dir) const {
  if (spec_.sample) return;
  FE2DEM_CHECK(as_read_.size() == p.size(), "dem_rve: the samples as read are not those of these prototypes");
  for (std::size_t k = 0; k < p.size(); ++k)
    save_checkpoint((dir / (k == 0 ? std::string("rve_sample.h5") : "rve_sample_" + std::to_string(k) + ".h5"))
                        .string(),
                    as_read_[k], RunPosition{});
}

nlohmann::json DemRveMaterial::counters(MPI_Comm comm) const {
  long counts[3] = {DemRve::unsettled_trials(), DemRve::dem_trials(), DemRve::linearised_trials()};
  long long steps = DemRve::dem_steps();
  MPI_Allreduce(MPI_IN_PLACE, counts, 3, MPI_LONG, MPI_SUM, comm);
  MPI_Allreduce(MPI_IN_PLACE, &steps, 1, MPI_LONG_LONG, MPI_SUM, comm);
  return {{"unsettled_trials", counts[0]}, {"dem_trials", counts[1]}, {"dem_steps", steps},
          {"linearised_trials", counts[2]}};
}

void DemRveMaterial::resume_counters(const nlohmann::json& c, MPI_Comm comm) const {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0)  // the summary sums the ranks: the earlier totals are added once
    DemRve::resume_counts(c.at("unsettled_trials").get<long>(), c.at("dem_trials").get<long>(),
                          c.at("dem_steps").get<long long>(), c.at("linearised_trials").get<long>());
}

nlohmann::json DemRveMaterial::summary(const Prototypes& p, MPI_Comm comm) const {
  const nlohmann::json c = counters(comm);
  const long trials = c["dem_trials"].get<long>();
  const QuasiStaticRule& h = spec_.settings->hold;
  return {{"rve",
           {{"particles", dynamic_cast<const DemRve&>(*p[0]).committed_system().particles.size()},
            {"variants", p.size()},
            {"tangent", tangent_name(spec_.settings->tangent)},
            {"hold", {{"criterion", criterion_name(h.criterion)}, {"tolerance", h.tolerance},
                      {"relaxation", relaxation_name(h.relaxation)}}},
            {"adaptive_strain", spec_.settings->adaptive_strain},
            {"unsettled_trials", c["unsettled_trials"]},
            {"dem_trials", trials},
            {"dem_steps_per_trial", trials > 0 ? c["dem_steps"].get<double>() / double(trials) : 0.0},
            {"linearised_trials", c["linearised_trials"]}}}};
}

void register_dem_rve_material(MaterialRegistry& registry) {
  registry.add("dem_rve", [](InputMap& m, const std::filesystem::path& dir) {
    return std::make_shared<const DemRveMaterial>(read_rve_spec(m, dir, kDefaultAdaptiveStrain));
  });
}

}  // namespace fe2dem
