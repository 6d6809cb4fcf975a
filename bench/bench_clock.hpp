#pragma once
// Clocks and statistics shared by the benchmarks: thread and process CPU time, wall time, the
// median and quantiles, and the repository's directory (for the shipped scenarios).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

namespace dtpp::bench {

/// The repository, from a benchmark's compile-time path (`__FILE__` of bench/<name>.cpp).
inline std::string sourceDir(const std::string& file) {
  const size_t p = file.rfind("/bench/");
  return p == std::string::npos ? "." : file.substr(0, p);
}

inline double cpuSeconds(clockid_t clock) {
  timespec ts;
  clock_gettime(clock, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
/// CPU time of the calling thread: what a step costs, whatever else the machine runs.
inline double threadCpuSeconds() {
  return cpuSeconds(CLOCK_THREAD_CPUTIME_ID);
}
/// CPU time of every thread of the process (work spread over threads).
inline double processCpuSeconds() {
  return cpuSeconds(CLOCK_PROCESS_CPUTIME_ID);
}
inline double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The median (mean of the middle two for an even count); 0 for no values.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// The q-quantile by nearest rank (index round(q (n - 1)) of the sorted values); 0 for none.
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t i = static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

}  // namespace dtpp::bench
