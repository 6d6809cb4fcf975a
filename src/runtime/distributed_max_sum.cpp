#include "dtpp/runtime/distributed_max_sum.hpp"

#include <limits>
#include <stdexcept>

namespace dtpp {

std::optional<AgentId> factorHost(const FactorGraph& graph, int k) {
  const auto& candidates = graph.candidatesOf(k);
  if (candidates.empty()) return std::nullopt;
  AgentId host = graph.agentId(candidates[0]);
  for (int a : candidates) host = std::min(host, graph.agentId(a));
  return host;
}

namespace {

class Bookkeeping {
 public:
  Bookkeeping(const FactorGraph& graph, bool anytime)
      : graph_(graph), anytime_(anytime), best_(graph.numAgents(), -1) {}
  // MaxSumSolver's anytime rule on the decisions of iteration `it`.
  void record(int it, const std::map<AgentId, MaxSumRound>& batches) {
    FactorGraph::Choice choice(graph_.numAgents(), -1);
    for (int a = 0; a < graph_.numAgents(); ++a) {
      const auto& d = batches.at(graph_.agentId(a)).decision;
      choice[a] = d ? graph_.taskIndex(*d) : -1;
    }
    const double value = graph_.value(choice);
    if (!anytime_ || value > best_value_) {
      best_value_ = value;
      best_ = choice;
      best_iteration_ = it;
    }
  }
  const FactorGraph::Choice& best() const { return best_; }
  int bestIteration() const { return best_iteration_; }

 private:
  const FactorGraph& graph_;
  bool anytime_;
  FactorGraph::Choice best_;
  double best_value_ = -std::numeric_limits<double>::infinity();
  int best_iteration_ = 0;
};

bool anyChanged(const std::map<AgentId, MaxSumRound>& batches) {
  for (const auto& [id, b] : batches)
    if (b.changed) return true;
  return false;
}

}  // namespace

AllocationResult runDistributedMaxSum(const FactorGraph& graph, AgentId self,
                                      const MaxSumParams& params, const MaxSumExchange& exchange) {
  const MaxSumSolver validate(params);  // throws for bad parameters like the in-process solver
  (void)validate;
  const int me = graph.agentIndex(self);
  if (me < 0)
    throw std::invalid_argument("runDistributedMaxSum: robot is not an agent of the graph");
  VariableNode variable = graph.makeVariableNode(me, params.damping, params.tie_break);
  std::map<TaskId, FactorNode> factors;  // hosted, by task id
  for (int k = 0; k < graph.numTasks(); ++k)
    if (factorHost(graph, k) == self)
      factors.emplace(graph.taskId(k), graph.makeFactorNode(k, params.damping));

  Bookkeeping book(graph, params.anytime);
  AllocationResult result;
  result.status = AllocationStatus::IterationLimit;
  std::optional<TaskId> decision;
  int it = 0;
  while (it < params.max_iterations) {
    ++it;
    // Round Q: this robot's q messages, and the decision of the previous iteration.
    MaxSumRound q_round{MaxSumPhase::kQ, it, false, decision, variable.computeMessages(), {}};
    q_round.changed = variable.lastChange() > params.tolerance;
    const auto q_all = exchange(q_round);
    if (it > 1) book.record(it - 1, q_all);
    for (const auto& [sender, batch] : q_all)
      for (const QMessage& q : batch.q) {
        auto f = factors.find(q.task);
        if (f != factors.end()) f->second.receive(q);
      }
    // Round R: the hosted factors' r messages.
    MaxSumRound r_round{MaxSumPhase::kR, it, false, std::nullopt, {}, {}};
    for (auto& [task, factor] : factors) {
      for (const RMessage& r : factor.computeMessages()) r_round.r.push_back(r);
      r_round.changed = r_round.changed || factor.lastChange() > params.tolerance;
    }
    const auto r_all = exchange(r_round);
    for (const auto& [sender, batch] : r_all)
      for (const RMessage& r : batch.r)
        if (r.agent == self) variable.receive(r);
    decision = variable.decide();
    const bool converged = !anyChanged(q_all) && !anyChanged(r_all);
    if (converged || it == params.max_iterations) {
      const auto d_all = exchange({MaxSumPhase::kDecision, it, false, decision, {}, {}});
      book.record(it, d_all);
      if (converged) result.status = AllocationStatus::Converged;
      break;
    }
  }
  result.iterations = it;
  result.best_iteration = book.bestIteration();
  result.assignment = graph.toAssignment(book.best());
  result.objective = evaluateAssignment(graph.problem(), result.assignment);
  return result;
}

}  // namespace dtpp
