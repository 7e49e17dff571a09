// SPDX-License-Identifier: MIT
#include "base/memory.h"

#include <fstream>
#include <sstream>
#include <string>

namespace fe2dem {

std::optional<double> available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string key, unit;
    double value = 0;
    if (s >> key >> value >> unit && key == "MemAvailable:" && unit == "kB") return value * 1024;
  }
  return std::nullopt;
}

}  // namespace fe2dem
