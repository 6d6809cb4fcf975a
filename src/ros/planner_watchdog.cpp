#include "dtpp/ros/planner_watchdog.hpp"

#include <ros/ros.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>

namespace dtpp {

namespace {

std::atomic<int> g_signal{0};

extern "C" void onStopSignal(int sig) {
  if (g_signal.exchange(sig) != 0) {
    // Second signal: the user insists. Only async-signal-safe calls here.
    const char msg[] = "planner_node: second signal, exiting now\n";
    (void)!write(STDERR_FILENO, msg, sizeof(msg) - 1);
    _exit(130);
  }
  // Nothing else: the planning loop sees the signal at its next wait and returns; roscpp shuts
  // down when the process ends, so that the goodbye still reaches rosout.
}

std::string seconds(std::chrono::milliseconds d) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f s", std::chrono::duration<double>(d).count());
  return buf;
}

}  // namespace

void installStopSignalHandlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof(sa));
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int stopSignalReceived() {
  return g_signal.load();
}

PlannerWatchdog::PlannerWatchdog(Probes probes, Options options)
    : probes_(std::move(probes)),
      options_(options),
      master_last_seen_(std::chrono::steady_clock::now()),
      robot_hint_(master_last_seen_) {
  thread_ = std::thread([this] { loop(); });
}

PlannerWatchdog::~PlannerWatchdog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::optional<PlannerStop> PlannerWatchdog::stop() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stop_;
}

std::optional<PlannerStop> PlannerWatchdog::check() {
  using Kind = PlannerStop::Kind;
  const std::string& name = probes_.node_name;
  if (const int sig = stopSignalReceived())
    return PlannerStop{Kind::kSignal,
                       name + ": " + (sig == SIGINT ? "interrupted (Ctrl-C)" : "terminated") +
                           "; leaving the team",
                       130};
  if (!ros::ok())
    return PlannerStop{Kind::kRosShutdown,
                       name +
                           ": ROS shut this node down, most likely because another node "
                           "registered the same name (a second planner with this robot id?); "
                           "leaving the team",
                       6};
  const auto now = std::chrono::steady_clock::now();
  if (ros::master::check()) {
    master_last_seen_ = now;
  } else if (now - master_last_seen_ >= options_.master_timeout) {
    return PlannerStop{Kind::kMasterLost,
                       name + ": the ROS master at " + ros::master::getURI() +
                           " has been unreachable for " + seconds(options_.master_timeout) +
                           "; leaving the team",
                       7};
  }
  if (options_.robot_timeout.count() > 0 && probes_.robot_subscribers) {
    if (probes_.robot_subscribers() > 0) {
      robot_seen_ = true;
      robot_last_seen_ = now;
    } else if (robot_seen_ && now - robot_last_seen_ >= options_.robot_timeout) {
      return PlannerStop{Kind::kRobotLost,
                         name + ": the simulator is gone (nothing has subscribed to " +
                             probes_.robot_topic + " for " + seconds(options_.robot_timeout) +
                             "); leaving the team",
                         8};
    } else if (!robot_seen_ && now - robot_hint_ >= std::chrono::seconds(30)) {
      robot_hint_ = now;  // not an error: the simulator may be started after the planners
      ROS_WARN("%s: nothing subscribes to %s yet; is a simulator running?", name.c_str(),
               probes_.robot_topic.c_str());
    }
  }
  return std::nullopt;
}

void PlannerWatchdog::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  std::chrono::steady_clock::time_point deadline{};
  while (!quit_) {
    wake_.wait_for(lock, options_.period, [this] { return quit_; });
    if (quit_) break;
    const auto now = std::chrono::steady_clock::now();
    if (!stop_) {
      lock.unlock();
      std::optional<PlannerStop> s = check();  // master calls block: not under the lock
      lock.lock();
      if (s) {
        stop_ = std::move(s);
        stopped_ = true;
        deadline = now + options_.exit_grace;
      }
    } else if (now >= deadline) {
      std::fprintf(stderr, "%s (did not stop within %s; exiting now)\n", stop_->message.c_str(),
                   seconds(options_.exit_grace).c_str());
      _exit(stop_->exit_status);
    }
  }
}

}  // namespace dtpp
