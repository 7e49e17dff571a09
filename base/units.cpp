// SPDX-License-Identifier: MIT
#include "base/units.h"

#include <cmath>

namespace fe2dem {

double Units::to_si(Dim d) const {
  return std::pow(mass_unit, d.mass) * std::pow(length_unit, d.length) *
         std::pow(time_unit, d.time);
}

std::string si_unit_name(Dim d) {
  const auto part = [](const char* u, int e) -> std::string {
    if (e == 0) return "";
    if (e == 1) return u;
    return std::string(u) + "^" + std::to_string(e);
  };
  std::string num, den;
  const auto add = [](std::string& s, const std::string& p) {
    if (p.empty()) return;
    if (!s.empty()) s += " ";
    s += p;
  };
  add(d.mass > 0 ? num : den, part("kg", std::abs(d.mass)));
  add(d.length > 0 ? num : den, part("m", std::abs(d.length)));
  add(d.time > 0 ? num : den, part("s", std::abs(d.time)));
  if (num.empty() && den.empty()) return "-";
  if (num.empty()) num = "1";
  return den.empty() ? num : num + "/" + (den.find(' ') != std::string::npos ? "(" + den + ")" : den);
}

}  // namespace fe2dem
