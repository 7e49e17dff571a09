// SPDX-License-Identifier: MIT
#include "base/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace fe2dem {

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& fn) {
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  const std::size_t chunk = std::max<std::size_t>(1, n / (32 * std::size_t(std::max(threads, 1))));
  const auto work = [&] {
    for (std::size_t k0; (k0 = next.fetch_add(chunk)) < n;) {
      for (std::size_t k = k0; k < std::min(n, k0 + chunk); ++k) {
        try {
          fn(k);
        } catch (...) {
          errors[k] = std::current_exception();
        }
      }
    }
  };
  const std::size_t extra = std::min<std::size_t>(threads > 1 ? std::size_t(threads) - 1 : 0, n > 0 ? n - 1 : 0);
  std::vector<std::thread> pool;
  pool.reserve(extra);
  for (std::size_t t = 0; t < extra; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

int default_threads(int ranks_on_node) {
  const int hw = int(std::thread::hardware_concurrency());
  return std::max(1, (hw > 0 ? hw : 1) / std::max(1, ranks_on_node));
}

}  // namespace fe2dem
