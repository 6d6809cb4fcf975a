#include "dtpp/runtime/runtime_clock.hpp"

#include <thread>

namespace dtpp {

RuntimeClock::TimePoint SteadyRuntimeClock::now() {
  return std::chrono::steady_clock::now();
}

void SteadyRuntimeClock::sleepFor(Duration d) {
  std::this_thread::sleep_for(d);
}

RuntimeClock::TimePoint ManualRuntimeClock::now() {
  std::lock_guard<std::mutex> lock(mutex_);
  const TimePoint t = now_;
  now_ += per_read_;
  return t;
}

void ManualRuntimeClock::advance(Duration d) {
  std::lock_guard<std::mutex> lock(mutex_);
  now_ += d;
}

std::shared_ptr<RuntimeClock> steadyRuntimeClock() {
  static const std::shared_ptr<RuntimeClock> clock = std::make_shared<SteadyRuntimeClock>();
  return clock;
}

}  // namespace dtpp
