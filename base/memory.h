// SPDX-License-Identifier: MIT
#pragma once
// What this node can hold: a run's size is checked against it before allocation, so that a
// typo (cells in thousands, a box in mm) is refused naming its key instead of dying in an
// allocator.
#include <cstdint>
#include <optional>

namespace fe2dem {

/// MemAvailable of /proc/meminfo (bytes): what this node can give a new allocation
/// without swapping; none where the file is not there or unreadable.
std::optional<double> available_memory_bytes();

}  // namespace fe2dem
