#pragma once
// Why a planner process stops before its last step, and the thread that notices: Ctrl-C or
// SIGTERM, ROS shutting the node down (another node took its name), the ROS master gone, the
// simulator gone (nothing subscribes to the robot's commands any more). The planning loop asks
// stopRequested() at every wait (RuntimeOptions::stop_requested) and leaves; peers then see its
// heartbeats stop and drop it after their ~member_timeout. A stop that the loop does not honour
// within `exit_grace` (e.g. a long computation) ends the process with the stop's exit status; a
// second Ctrl-C ends it at once.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace dtpp {

struct PlannerStop {
  enum class Kind { kSignal, kRosShutdown, kMasterLost, kRobotLost };
  Kind kind = Kind::kSignal;
  std::string message;  ///< one line for the log, says what happened and what to check
  int exit_status = 130;
};

/// Installs SIGINT and SIGTERM handlers (call instead of roscpp's: ros::init with
/// ros::init_options::NoSigintHandler): the first signal requests a clean stop (the node stays
/// connected until it has said goodbye), a second one ends the process at once with status 130.
void installStopSignalHandlers();
/// The signal number received by those handlers, 0 if none.
int stopSignalReceived();

class PlannerWatchdog {
 public:
  struct Probes {
    std::string node_name;  ///< for the messages
    /// Live subscribers of the robot's command topic (the simulator; a killed process's
    /// connection closes, so it stops counting at once).
    std::function<int()> robot_subscribers;
    std::string robot_topic;  ///< that topic, for the messages
  };
  struct Options {
    std::chrono::milliseconds period{250};           ///< how often the checks run
    std::chrono::milliseconds master_timeout{5000};  ///< master unreachable this long: stop
    /// The robot's command topic had a subscriber and has had none this long: stop; 0 off.
    std::chrono::milliseconds robot_timeout{10000};
    std::chrono::milliseconds exit_grace{10000};  ///< stop not honoured this long: _exit
  };

  PlannerWatchdog(Probes probes, Options options);
  ~PlannerWatchdog();
  PlannerWatchdog(const PlannerWatchdog&) = delete;
  PlannerWatchdog& operator=(const PlannerWatchdog&) = delete;

  /// Thread-safe; true once a stop has been decided (it never goes back).
  bool stopRequested() const { return stopped_.load(); }
  /// The stop, once stopRequested().
  std::optional<PlannerStop> stop() const;

 private:
  void loop();
  std::optional<PlannerStop> check();

  Probes probes_;
  Options options_;
  std::atomic<bool> stopped_{false};
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool quit_ = false;
  std::optional<PlannerStop> stop_;
  std::chrono::steady_clock::time_point master_last_seen_;
  bool robot_seen_ = false;  ///< the command topic has had a subscriber
  std::chrono::steady_clock::time_point robot_last_seen_, robot_hint_;
  std::thread thread_;
};

}  // namespace dtpp
