// SPDX-License-Identifier: MIT
#include "coupling/dem_rve_material.h"

#include "micro/io/checkpoint.h"

namespace fe2dem {

Prototypes DemRveMaterial::make_prototypes(MPI_Comm comm, std::ostream* log) const {
  std::vector<System> samples = prepare_rve_samples(spec_, comm, log);
  Prototypes p;
  for (System& s : samples) p.push_back(std::make_unique<DemRve>(std::move(s), spec_.settings));
  return p;
}

void DemRveMaterial::write_outputs(const Prototypes& p, const std::filesystem::path& dir) const {
  if (spec_.sample) return;
  for (std::size_t k = 0; k < p.size(); ++k)
    save_checkpoint((dir / (k == 0 ? std::string("rve_sample.h5") : "rve_sample_" + std::to_string(k) + ".h5"))
                        .string(),
                    dynamic_cast<const DemRve&>(*p[k]).committed_system(), RunPosition{});
}

nlohmann::json DemRveMaterial::summary(const Prototypes& p, MPI_Comm comm) const {
  long unsettled = DemRve::unsettled_trials();
  MPI_Allreduce(MPI_IN_PLACE, &unsettled, 1, MPI_LONG, MPI_SUM, comm);
  return {{"rve",
           {{"particles", dynamic_cast<const DemRve&>(*p[0]).committed_system().particles.size()},
            {"variants", p.size()},
            {"tangent", tangent_name(spec_.settings->tangent)},
            {"unsettled_trials", unsettled}}}};
}

void register_dem_rve_material(MaterialRegistry& registry) {
  registry.add("dem_rve", [](InputMap& m, const std::filesystem::path& dir) {
    return std::make_shared<const DemRveMaterial>(read_rve_spec(m, dir));
  });
}

}  // namespace fe2dem
