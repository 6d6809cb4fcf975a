#pragma once
// planner_node's parameters (all private, `~name`; durations in seconds): one struct, one loader.
// Every default comes from the core options structs (RuntimeOptions, ClosedLoopOptions,
// TeamPlannerOptions via the scenario's planner section, TransportConfig, LcmTransportOptions) or
// from the scenario (steps, world markers); the loader only reads what is set and never restates
// a default. The table of
// parameters is in README.md ("planner_node") and docs/runtime.md.

#include <chrono>
#include <cstdint>
#include <string>

#include "dtpp/comm/lcm_transport.hpp"
#include "dtpp/comm/transport_config.hpp"
#include "dtpp/core/loop/closed_loop.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/ros/planner_watchdog.hpp"
#include "dtpp/runtime/planner_runtime.hpp"

namespace dtpp {

class ParamLoader;

struct PlannerNodeParams {
  std::string scenario_path;  ///< ~scenario (required)
  std::string scenario_text;  ///< the file's text (part of the team fingerprint)
  Scenario scenario;
  AgentId robot_id = 0;  ///< ~robot_id (required, an agent of the scenario)
  int steps = 0;         ///< ~steps; default defaultSteps(scenario)
  /// ~prefetch_steps: policies of the tasks of the next N steps synthesized on a worker thread
  /// (PolicyLibrary::startWorker); 0 = in the step. Decisions do not depend on it.
  int prefetch_steps = 0;
  /// ~seed, ~allocator, ~local_resolution; planner options from the scenario's planner section.
  ClosedLoopOptions loop;
  RuntimeOptions runtime;  ///< RuntimeOptions' defaults are the node's (auto start, rejoin)
  /// ~heartbeat_thread: heartbeats from a separate thread and LCM transport every
  /// ~heartbeat_period (then runtime.heartbeat_period is 0), else from the planning loop.
  bool heartbeat_thread = true;
  std::chrono::milliseconds heartbeat_period = RuntimeOptions{}.heartbeat_period;
  TransportConfig transport;   ///< ~team, ~drop_rate (receive loss); identity set by the node
  LcmTransportOptions lcm;     ///< ~lcm_url
  std::string record;          ///< ~record: JSON Lines file of the step records ("" = none)
  bool markers = true;         ///< ~markers: publish this robot's markers on /dtpp/markers
  bool world_markers = false;  ///< ~world_markers; default: robot_id is the lowest agent id
  /// ~progress_period: a progress line (step, rate) on rosout this often; 0 = never.
  std::chrono::milliseconds progress_period{10000};
  /// ~master_timeout (ROS master unreachable, exit 7), ~robot_timeout (simulator gone, exit 8).
  PlannerWatchdog::Options watchdog;
};

/// Reads every parameter of the table; throws InputError naming node, parameter and value for a
/// missing required one, a wrong type, a value out of range or an unknown name (allocator, start,
/// die_point), and what loadScenario throws for a bad scenario file.
PlannerNodeParams loadPlannerNodeParams(const ParamLoader& p);

}  // namespace dtpp
