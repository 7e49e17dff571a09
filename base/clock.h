// SPDX-License-Identifier: MIT
#pragma once
// Wall-clock timing of runs, trials and assembly.
#include <chrono>

namespace fe2dem {

/// Seconds elapsed since t0 (steady clock).
inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace fe2dem
