#pragma once
// Value ranges a received team message must respect to be delivered (issue 6, item 5:
// "out-of-range messages are counted and dropped"). A node fills these from its scenario; the
// defaults only bound sizes so that a hostile buffer cannot make a node allocate much.

#include <vector>

#include "dtpp/core/types.hpp"

namespace dtpp {

struct MessageLimits {
  /// Known robot ids. Non-empty: every robot id in a message (sender, members, receivers,
  /// candidates, ...) must be one of them. Empty: any id in [min_agent_id, max_agent_id].
  std::vector<AgentId> agents;
  AgentId min_agent_id = -1000000;
  AgentId max_agent_id = 1000000;

  /// Cells must satisfy 0 <= x < grid_width and 0 <= y < grid_height.
  int grid_width = 1 << 16;
  int grid_height = 1 << 16;
  /// Actions are 0 <= a < num_actions (the grid world has N, S, W, E, IDLE).
  int num_actions = 5;
  /// Observations are 0 <= o < num_observations (ObsId bitmask over uncertain cells, then goal
  /// candidates).
  int num_observations = 1 << 30;
  /// Steps are 0 <= t <= max_step; max-sum iterations 0 <= n <= max_iterations.
  int max_step = 1 << 30;
  int max_iterations = 1 << 20;
  /// A task's goal candidates are 0 <= j < num_goal_candidates (the scenario's count).
  int num_goal_candidates = 30;

  /// Size bounds (the wire format caps every array at 32767 elements anyway).
  int max_team_size = 1024;       ///< members, acks, robots lists
  int max_tasks = 1024;           ///< tasks per announcement / state transfer
  int max_domain = 1025;          ///< values per max-sum message (|M^i| <= max_tasks + 1)
  int max_entries = 16384;        ///< max-sum messages per batch
  int max_goal_cells = 4096;      ///< cells per goal set
  int max_reward_levels = 1025;   ///< entries of [r_0, r_1, ...]
  int max_belief_size = 32767;    ///< |E|
  int max_value_entries = 32767;  ///< points per task_values_t
  /// Planning states (task_values_t) are 0 <= s < num_states.
  int num_states = 1 << 30;

  /// |sum_e b(e) - 1| must not exceed this.
  double belief_sum_tolerance = 1e-6;
};

}  // namespace dtpp
