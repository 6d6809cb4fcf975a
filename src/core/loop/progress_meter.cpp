#include "dtpp/core/loop/progress_meter.hpp"

#include <cstdio>

namespace dtpp {

ProgressMeter::ProgressMeter(int total, std::chrono::milliseconds period, Clock::time_point start)
    : total_(total), period_(period), start_(start), last_(start) {}

std::optional<std::string> ProgressMeter::update(int done, Clock::time_point now) {
  if (period_.count() <= 0 || now - last_ < period_) return std::nullopt;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
  char buf[160];
  int n = total_ > 0 ? std::snprintf(buf, sizeof(buf), "step %d/%d (%d%%), %.2g steps/s", done,
                                     total_, static_cast<int>(100.0 * done / total_), rate)
                     : std::snprintf(buf, sizeof(buf), "step %d, %.2g steps/s", done, rate);
  if (total_ > 0 && rate > 0.0 && done < total_ && n > 0 && n < static_cast<int>(sizeof(buf)))
    std::snprintf(buf + n, sizeof(buf) - n, ", about %.0f s left", (total_ - done) / rate);
  return std::string(buf);
}

}  // namespace dtpp
