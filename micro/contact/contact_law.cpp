// SPDX-License-Identifier: MIT
#include "micro/contact/contact_law.h"

#include <algorithm>

namespace fe2dem {

double contact_energy(const ContactLaw& law, const ContactHistory& h, double overlap, double a_i,
                      double a_j) {
  const double delta = std::max(0.0, overlap - h.offset);
  return luding_normal_energy(law.normal, delta, law.normal.delta_star(a_i, a_j), h.normal) +
         tangential_energy(law.sliding, h.sliding) + tangential_energy(law.rolling, h.rolling) +
         tangential_energy(law.torsion, h.torsion) +
         (law.mastic.active() ? 0.5 * h.mastic.force * h.mastic.force / law.mastic.k : 0.0);
}

}  // namespace fe2dem
