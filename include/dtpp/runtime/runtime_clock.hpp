#pragma once
// The runtime's source of time: every timeout, resend period and heartbeat of the protocol reads
// this clock, never the wall clock directly. Production uses the steady clock; a test can inject
// a ManualRuntimeClock and drive time itself (e.g. make a member time out without waiting).

#include <chrono>
#include <memory>
#include <mutex>

namespace dtpp {

class RuntimeClock {
 public:
  using Duration = std::chrono::steady_clock::duration;
  using TimePoint = std::chrono::steady_clock::time_point;
  virtual ~RuntimeClock() = default;
  virtual TimePoint now() = 0;
  /// Blocks (or, for a test clock, advances) for `d`.
  virtual void sleepFor(Duration d) = 0;
};

/// std::chrono::steady_clock and std::this_thread::sleep_for.
class SteadyRuntimeClock : public RuntimeClock {
 public:
  TimePoint now() override;
  void sleepFor(Duration d) override;
};

/// Test time that moves only when told: advance() moves it forward at once, sleepFor() advances
/// instead of sleeping, and every now() advances it by `per_read` after reading (so that a loop
/// that waits in polls sees time pass without real waiting). Thread-safe.
class ManualRuntimeClock : public RuntimeClock {
 public:
  explicit ManualRuntimeClock(Duration per_read = Duration(0)) : per_read_(per_read) {}
  TimePoint now() override;
  void sleepFor(Duration d) override { advance(d); }
  void advance(Duration d);

 private:
  std::mutex mutex_;
  Duration per_read_;
  TimePoint now_{};
};

/// The process-wide steady clock (RuntimeOptions::clock when none is given).
std::shared_ptr<RuntimeClock> steadyRuntimeClock();

inline double seconds(RuntimeClock::Duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace dtpp
