// A small fixed pool for independent tasks (the hunting scans, the bifurcation sweeps).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace rrw {

// Calls body(i) for every i in [0, n) on up to `threads` threads (0: one per hardware thread),
// taking the indices in increasing order. An exception from a task stops the tasks not yet
// started and comes out of parallelFor once every worker has stopped (the first one thrown,
// if several are): escaping a std::jthread it would end the program with std::terminate.
template <class F>
void parallelFor(std::size_t n, unsigned threads, F&& body) {
  unsigned k = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  k = static_cast<unsigned>(std::min<std::size_t>(k, n));
  if (k <= 1) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::mutex failed_mutex;
  std::exception_ptr failed;
  {
    std::vector<std::jthread> pool;
    pool.reserve(k);
    for (unsigned j = 0; j < k; ++j)
      pool.emplace_back([&] {
        try {
          for (std::size_t i; (i = next.fetch_add(1)) < n;) body(i);
        } catch (...) {
          next.store(n);  // no further task starts
          const std::lock_guard lock(failed_mutex);
          if (!failed) failed = std::current_exception();
        }
      });
  }  // joins
  if (failed) std::rethrow_exception(failed);
}

}  // namespace rrw
