#pragma once
// Set-up shared by the nodes that play an outsider on a team's multicast group
// (test/attacks/attack_node.cpp, test/ros/fuzz_node.cpp): the scenario named by ~scenario and a
// TransportConfig with the planners' fingerprint (from ~seed, ~allocator, ~local_resolution,
// ~external_tasks, as planner_node computes it), ~team and message limits of that scenario.
// Throws InputError (via ParamLoader or loadScenario) on a bad parameter or scenario.

#include <fstream>
#include <sstream>
#include <string>

#include "dtpp/comm/transport_config.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/ros/param_loader.hpp"
#include "dtpp/ros/planner_node.hpp"

namespace dtpp {
namespace test {

struct TeamOutsider {
  std::string scenario_path;
  Scenario scenario;
  TransportConfig config;  ///< self_id and incarnation left for the caller
};

inline TeamOutsider teamOutsider(const ParamLoader& p) {
  TeamOutsider o;
  o.scenario_path = p.requiredString("scenario");
  o.scenario = loadScenario(o.scenario_path);
  std::ifstream in(o.scenario_path);
  std::stringstream text;
  text << in.rdbuf();
  const int seed = p.get<int>("seed", 1);
  TransportConfig& cfg = o.config;
  cfg.team = p.get<int>("team", 0);
  cfg.fingerprint = plannerFingerprint(
      text.str(), static_cast<std::uint64_t>(seed), p.get<std::string>("allocator", "maxsum"),
      p.get<bool>("local_resolution", true), p.get<bool>("external_tasks", false));
  for (const AgentSpec& a : o.scenario.agents) cfg.limits.agents.push_back(a.id);
  cfg.limits.grid_width = o.scenario.world.width();
  cfg.limits.grid_height = o.scenario.world.height();
  cfg.limits.num_observations = 1 << o.scenario.world.numUncertain();
  return o;
}

}  // namespace test
}  // namespace dtpp
