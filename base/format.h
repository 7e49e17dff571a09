// SPDX-License-Identifier: MIT
#pragma once
// A number as text with `precision` significant digits (the stream's default notation),
// for messages, reports and written decks.
#include <sstream>
#include <string>

namespace fe2dem {

inline std::string format_number(double x, int precision) {
  std::ostringstream os;
  os.precision(precision);
  os << x;
  return os.str();
}

}  // namespace fe2dem
