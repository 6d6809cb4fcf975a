#pragma once
// Shared by the rostest checkers (step_checker, physics_checker, fault_checker): the reader of the
// planners' step records and the offline comparison with dtpp_run. A planner_node started with
// ~record writes one JSON object per completed step (JSON Lines; fields t, robot, cell [x, y],
// commitment (task id or null), action, expected_pure_reward, digests_agree, ...); the same
// decisions are published as dtpp/StepRecord on /dtpp/steps. The decentralized team must decide
// exactly what the offline closed loop (paper, Algorithm 1 run centrally, = dtpp_run) decides for
// the same scenario and seed. Uses gtest assertions: link gtest.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dtpp/core/loop/closed_loop.hpp"
#include "dtpp/core/scenario.hpp"

namespace dtpp::test {

/// What one planner decided at one step.
struct RecordedDecision {
  Cell cell;                          ///< the robot's cell at t
  std::optional<TaskId> commitment;   ///< nullopt: the paper's empty set (idle)
  std::string action;                 ///< N, S, W, E or IDLE (gridActionName)
  double expected_pure_reward = 0.0;  ///< sum_k F_k at the team's allocation (reward units)
  bool digests_agree = false;         ///< every robot held the same task set and belief
  /// Marginal probabilities of the uncertain cells (~record field "belief"; empty if absent).
  std::vector<double> belief;
  /// The team this robot stepped with, and the digests it held (fields members, task_digest,
  /// state_digest; empty / 0 if absent).
  std::vector<AgentId> members;
  std::int64_t task_digest = 0, state_digest = 0;
};

/// Decisions by (step, robot).
using RecordedDecisions = std::map<std::pair<Time, AgentId>, RecordedDecision>;

/// The non-empty items of a comma-separated list (the checkers' ~records parameter).
std::vector<std::string> splitList(const std::string& comma_separated);

/// Every complete record line of the given ~record files. A planner writes its file as it goes,
/// so a line that does not parse (the one being written), lacks a field or is not a step record
/// is skipped, and a file that does not exist yet counts as empty. Never throws for file content.
RecordedDecisions readRecordFiles(const std::vector<std::string>& files);

/// The last line a planner writes to its ~record file when it finishes: its final status (the
/// /dtpp/planner_status JSON with "done": true: digest_mismatches, channel counters, ...).
/// Robot -> that object; robots that did not finish (yet) are absent. Never throws.
std::map<AgentId, std::string> readFinalStatuses(const std::vector<std::string>& files);

/// DTPP_TEST_TIME_SCALE from the environment (a positive number; 1 when unset or malformed):
/// every checker multiplies its time-outs by it, so a slow machine can be given more time.
double testTimeScale();

struct OfflineCompareOptions {
  /// Also expect digests_agree on every record.
  bool check_digests = true;
  /// External tasks admitted with ~task_admission_delay D, every task offered before step 0:
  /// compare with dtpp_run on the scenario's tasks (list and generator, as dtpp_run makes them)
  /// at their join steps max(t0, D), without the generator; tasks with tf <= that are dropped.
  int admission_delay = 0;
};

struct OfflineComparison {
  int compared = 0;        ///< decisions compared ((steps + 1) * robots when all were there)
  EpisodeSummary episode;  ///< the offline run's summary
};

/// Runs dtpp_run's loop (ClosedLoop over ScenarioModels, the scenario's synthesis and planner
/// options, `seed`) for `steps` steps and adds a gtest failure for every (t, robot) whose recorded
/// cell, commitment, action or expected pure reward (compared exactly: the team must be
/// bit-identical) differs, or that has no record, and expects (steps + 1) * robots comparisons.
/// Throws what building the models and the policy library throws (dtpp::InputError, ...).
OfflineComparison expectOfflineDecisions(const Scenario& scenario, std::uint64_t seed, int steps,
                                         const RecordedDecisions& recorded,
                                         const OfflineCompareOptions& options = {});

}  // namespace dtpp::test
