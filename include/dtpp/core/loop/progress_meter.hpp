#pragma once
// Progress lines for long runs (dtpp_run, planner_node): steps done, rate and time left, at most
// once per period so that a log stays readable. The caller passes the time in and prints the line.

#include <chrono>
#include <optional>
#include <string>

namespace dtpp {

class ProgressMeter {
 public:
  using Clock = std::chrono::steady_clock;

  /// `total` steps expected (0 or less: unknown, no percentage or time left); `period` between
  /// two lines (0: never report). The rate is measured from `start`.
  ProgressMeter(int total, std::chrono::milliseconds period, Clock::time_point start);

  /// `done` steps are complete at `now`. Returns a line such as
  /// "step 40/100 (40%), 2.5 steps/s, about 24 s left" when `period` has passed since the last
  /// line (or since start), else nullopt.
  std::optional<std::string> update(int done, Clock::time_point now);

 private:
  int total_;
  std::chrono::milliseconds period_;
  Clock::time_point start_;
  Clock::time_point last_;
};

}  // namespace dtpp
