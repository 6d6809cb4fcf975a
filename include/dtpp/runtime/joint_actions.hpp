#pragma once
// The computations of a step that every member performs alike on the same state (docs/runtime.md,
// steps 3 and 6): the evidence of V_t applied to the state of t - 1, the task set as the
// allocation sees it, and local resolution of the components (Obtain_partition, Loc_res,
// holdBackMoves). No messages here: StepRunner moves the inputs and results.

#include <map>
#include <optional>
#include <set>
#include <vector>

#include "dtpp/core/loop/team_planner.hpp"
#include "dtpp/runtime/message_store.hpp"
#include "dtpp/runtime/runtime_team_state.hpp"

namespace dtpp {

class JointActions {
 public:
  /// `planner` and `agents` (every scenario robot) must outlive this object.
  JointActions(const TeamPlanner& planner, const std::vector<AgentId>& agents,
               bool local_resolution);

  /// The evidence of step t: the barriers of V_t (`v`) applied to `prev`, the state of t - 1,
  /// into `state`; robots that left get the cells they may occupy. Returns the members whose
  /// barrier carried no evidence (protocol violations: only their cells are kept).
  int applyEvidence(const MessageStore& store, Time t, const std::set<AgentId>& v,
                    const RuntimeTeamState& prev, const Assignment& prev_assignment,
                    RuntimeTeamState& state) const;
  /// Step 0 with robots that never started: they stay where they are, blocked.
  void departAtStart(const std::set<AgentId>& v, RuntimeTeamState& state) const;
  /// The task set of the allocation: arrivals of robots that left are folded into the reward
  /// vector (R'(n) = R(n + k) for k such arrivals), which leaves every F_k unchanged.
  static std::map<TaskId, ActiveTask> allocationTasks(const RuntimeTeamState& state);

  /// Obtain_partition over every planning cell (departed robots included).
  std::vector<std::vector<AgentId>> components(const RuntimeTeamState& s,
                                               const PlanningCells& pc) const;
  /// Loc_res of one component followed by holdBackMoves (count in *held if given).
  std::map<AgentId, ActionId> resolveJoint(const RuntimeTeamState& s, const PlanningCells& pc,
                                           const Assignment& a,
                                           const std::vector<AgentId>& component, int* held) const;
  /// The action robot `d` (alive in `s`) takes at s.time() under assignment `a`.
  ActionId intendedAction(const RuntimeTeamState& s, const Assignment& a, AgentId d) const;
  /// The policy action of `d` for its commitment in `a`.
  ActionId ownAction(const RuntimeTeamState& s, const Assignment& a, AgentId d) const;
  /// Digest of what a component's resolution depends on (state, tasks, members, commitments).
  static std::int64_t resolutionDigest(const RuntimeTeamState& s, Time t, const Assignment& a,
                                       const std::vector<AgentId>& component);
  bool localResolution() const { return local_resolution_; }
  bool isAgent(AgentId id) const;

 private:
  std::vector<Cell> departedCells(const RuntimeTeamState& prev, const Assignment& a, AgentId d,
                                  const std::set<Cell>& occupied) const;

  const TeamPlanner& planner_;
  const std::vector<AgentId>& agents_;
  bool local_resolution_;
};

std::optional<TaskId> commitmentOf(const Assignment& a, AgentId id);

}  // namespace dtpp
