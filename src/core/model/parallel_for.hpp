#pragma once
// A parallel loop whose result cannot depend on the thread count: every index is processed by
// exactly one thread and writes only its own output, so 1 thread and N threads give the same bytes.

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace dtpp::detail {

/// Thread count for `requested` (0 = the machine's cores, at least 1).
inline int resolveThreads(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

/// Calls f(i) for i in [0, n) on up to `threads` threads (indices handed out in chunks of
/// `chunk`). The first exception thrown by f is rethrown here after all threads stop.
template <typename F>
void parallelFor(int n, int threads, int chunk, F f) {
  if (threads <= 1 || n <= chunk) {
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    try {
      for (int begin; (begin = next.fetch_add(chunk)) < n;)
        for (int i = begin; i < std::min(n, begin + chunk); ++i) f(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next = n;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, (n + chunk - 1) / chunk); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace dtpp::detail
