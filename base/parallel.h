// SPDX-License-Identifier: MIT
#pragma once
// Threads over independent work items (the Gauss points of one rank): a shared counter
// hands the items out in small chunks (n / (32 threads), at least one item), so a slow item
// holds up little and a cheap one does not pay a shared counter each. Each item's result
// goes to its own slot, so the results do not depend on the thread count.
#include <cstddef>
#include <functional>

namespace fe2dem {

/// Runs fn(k) once for every k in [0, n) on `threads` threads (the caller's included;
/// threads <= 1 runs them in order on the caller's). Every item runs even when some throw;
/// then the exception of the lowest k is rethrown.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& fn);

/// Threads per rank when the user does not say: the hardware threads shared by the ranks
/// of this node (at least 1). `ranks_on_node` is the number of MPI ranks sharing them.
int default_threads(int ranks_on_node);

}  // namespace fe2dem
