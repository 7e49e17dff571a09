// SPDX-License-Identifier: MIT
#include "macro/material/cam_clay_material.h"

#include <optional>

#include "base/csv_table.h"
#include "base/error.h"

namespace fe2dem {

Prototypes CamClayMaterial::make_prototypes(MPI_Comm, std::ostream*) const {
  Prototypes p;
  p.push_back(std::make_unique<HenckyCamClay>(p_));
  return p;
}

std::shared_ptr<const CamClayParams> read_cam_clay_params(InputMap& m, const std::filesystem::path& deck_dir,
                                                          bool plastic) {
  auto p = std::make_shared<CamClayParams>();
  if (m.one_of({"E", "elasticity"}) == "E") {
    p->youngs_modulus = m.number("E", dims::stress, Range::positive());
    p->nu = m.number("nu", dims::none, Range::open(-1, 0.5));
  } else {
    InputMap e = m.map("elasticity");
    e.choice("model", {"porous"}, "porous");
    PorousElasticity pe;
    pe.kappa = e.number("kappa", dims::none, Range::positive());
    pe.e0 = e.number("e0", dims::none, Range::positive());
    if (e.one_of({"tensile_limit", "tensile_limit_ratio"}) == "tensile_limit")
      pe.tensile_limit = e.number("tensile_limit", dims::stress, Range::positive());
    else
      pe.tensile_limit_ratio = e.number("tensile_limit_ratio", dims::none, Range::positive());
    pe.modulus_exponent = e.number("modulus_exponent", dims::none, Range{0.0, 1.0}, 1.0);
    if (pe.modulus_exponent != 1)
      pe.reference_pressure = e.number("reference_pressure", dims::stress, Range::positive());
    if ((pe.tied()) && !plastic)
      e.fail(pe.tensile_limit_ratio > 0 ? "tensile_limit_ratio" : "modulus_exponent",
             "tensile_limit or modulus_exponent 1 for an elastic material (an elasticity tied to the yield "
             "pressure needs Cam Clay's plasticity)");
    if (e.one_of({"shear_modulus", "nu"}) == "shear_modulus")
      pe.shear_modulus = e.number("shear_modulus", dims::stress, Range::positive());
    else
      p->nu = e.number("nu", dims::none, Range::open(-1, 0.5));
    e.finish();
    p->porous = pe;
  }
  p->plastic = plastic;
  if (p->plastic) {
    p->M = m.number("M", dims::none, Range::positive());
    p->beta = m.number("beta", dims::none, Range::positive(), 1.0);
    p->flow_stress_ratio = m.number("K", dims::none, Range{0.778, 1.0}, 1.0);
    p->flow_M = m.number("flow_M", dims::none, Range::non_negative(), 0.0);
    p->subloading_u = m.number("subloading_u", dims::none, Range::non_negative(), 0.0);
    if (m.has("initial_plastic_strain") && m.has("initial_yield_pressure"))
      m.fail("initial_yield_pressure", "either initial_plastic_strain or initial_yield_pressure, not both");
    p->initial_plastic_strain =
        m.number("initial_plastic_strain", dims::none, Range::non_negative(), 0.0);
    // The preconsolidation pressure: the initial plastic strain where the table reaches it.
    const std::optional<double> initial_pc = m.optional_number("initial_yield_pressure", dims::stress, Range::positive());
    p->tensile_strength = m.number("tensile_strength", dims::stress, Range::non_negative(), 0.0);
    InputMap h = m.map("hardening");
    const std::string measures =
        h.choice("measures", {"log_kirchhoff", "engineering_cauchy"}, "log_kirchhoff");
    std::vector<double> eps, pc;
    std::string where = h.file() + ": " + h.path();
    if (h.one_of({"points", "file"}) == "points") {
      for (const auto& r : h.rows("points", {dims::none, dims::stress})) {
        eps.push_back(r[0]);
        pc.push_back(r[1]);
      }
    } else {
      const std::filesystem::path f = deck_dir / h.string("file");
      const CsvTable t = CsvTable::read(f.string());
      const int ce = t.column("eps_vol_pl"), cp = t.column("p_c_Pa");
      for (const auto& r : t.rows()) {
        eps.push_back(t.number(r, ce, -1e-300, 1));
        pc.push_back(t.number(r, cp, 0, 1e300));
      }
      where = f.string();
    }
    h.finish();
    p->hardening = measures == "engineering_cauchy"
                       ? HardeningTable::from_engineering_cauchy(eps, pc, where)
                       : HardeningTable(eps, pc, where);
    if (initial_pc)
      p->initial_plastic_strain =
          p->hardening.strain_at(*initial_pc, m.file() + ": " + m.path() + ".initial_yield_pressure");
  }
  p->validate(m.file() + ": material");
  return p;
}

}  // namespace fe2dem
