#include "dtpp/core/allocation/max_sum_agent.hpp"

#include <algorithm>
#include <stdexcept>

#include "dtpp/core/error.hpp"

namespace dtpp {

std::optional<AgentId> factorHost(const FactorGraph& graph, int k) {
  const auto& candidates = graph.candidatesOf(k);
  if (candidates.empty()) return std::nullopt;
  AgentId host = graph.agentId(candidates[0]);
  for (int a : candidates) host = std::min(host, graph.agentId(a));
  return host;
}

namespace {

int agentIndexOrThrow(const FactorGraph& graph, AgentId self) {
  const int me = graph.agentIndex(self);
  if (me < 0) throw std::invalid_argument("MaxSumAgent: robot is not an agent of the graph");
  return me;
}

}  // namespace

MaxSumAgent::MaxSumAgent(const FactorGraph& graph, AgentId self, const MaxSumParams& params)
    : graph_(graph),
      self_(self),
      params_(MaxSumSolver(params).params()),  // throws for bad parameters
      variable_(graph.makeVariableNode(agentIndexOrThrow(graph, self), params.damping,
                                       params.tie_break)) {
  // A factor's host is one of its candidates: only our own tasks can be ours to host.
  for (const FactorGraph::Membership& m : graph.tasksOf(graph.agentIndex(self)))
    if (factorHost(graph, m.task) == self) {
      factors_.push_back(graph.makeFactorNode(m.task, params.damping));
      factor_tasks_.push_back(graph.taskId(m.task));
    }
  startIteration();
}

void MaxSumAgent::beginRound(MaxSumPhase phase, std::optional<TaskId> decision) {
  out_.phase = phase;
  out_.iteration = iteration_;
  out_.changed = false;
  out_.decision = decision;
  out_.q.clear();
  out_.r.clear();
}

// Round Q: this agent's q messages, and the decision of the previous iteration.
void MaxSumAgent::startIteration() {
  ++iteration_;
  beginRound(MaxSumPhase::kQ, decision_);
  variable_.appendMessages(out_.q);
  out_.changed = variable_.lastChange() > params_.tolerance;
}

// The anytime rule on the decisions of iteration `iteration`: keep the first best.
void MaxSumAgent::record(int iteration, const std::vector<std::optional<TaskId>>* decisions) {
  if (!decisions) return;
  choice_.resize(graph_.numAgents());
  for (int a = 0; a < graph_.numAgents(); ++a) {
    const auto& d = (*decisions)[a];
    choice_[a] = d ? graph_.taskIndex(*d) : -1;
  }
  double value = 0.0;
  try {
    value = graph_.value(choice_);
  } catch (const ProtocolViolation&) {
    ++violations_;  // a peer's decision outside its options: this iteration does not count
    return;
  }
  if (!params_.anytime || value > best_value_) {
    best_value_ = value;
    best_ = choice_;
    best_iteration_ = iteration;
  }
}

template <typename Node, typename Message>
void MaxSumAgent::deliverTo(Node& node, const Message& m) {
  try {
    node.receive(m);
  } catch (const ProtocolViolation&) {
    ++violations_;  // dropped
  }
}

void MaxSumAgent::deliver(const QMessage& q) {
  if (out_.phase != MaxSumPhase::kQ) return;
  const auto f = std::lower_bound(factor_tasks_.begin(), factor_tasks_.end(), q.task);
  if (f != factor_tasks_.end() && *f == q.task) deliverTo(factors_[f - factor_tasks_.begin()], q);
}

void MaxSumAgent::deliver(const RMessage& r) {
  if (out_.phase == MaxSumPhase::kR && r.agent == self_) deliverTo(variable_, r);
}

void MaxSumAgent::receive(const std::map<AgentId, MaxSumRound>& batches) {
  if (done_) return;
  bool any_changed = false;
  std::vector<std::optional<TaskId>> decisions(graph_.numAgents());
  for (int a = 0; a < graph_.numAgents(); ++a) {
    const MaxSumRound& b = batches.at(graph_.agentId(a));
    decisions[a] = b.decision;
  }
  for (const auto& [sender, batch] : batches) {
    any_changed = any_changed || batch.changed;
    for (const QMessage& q : batch.q) deliver(q);
    for (const RMessage& r : batch.r) deliver(r);
  }
  endRound(any_changed, &decisions);
}

void MaxSumAgent::endRound(bool any_changed, const std::vector<std::optional<TaskId>>* decisions) {
  if (done_) return;
  switch (out_.phase) {
    case MaxSumPhase::kQ:
      if (iteration_ > 1) record(iteration_ - 1, decisions);
      q_changed_ = any_changed;
      // Round R: the hosted factors' r messages.
      beginRound(MaxSumPhase::kR, std::nullopt);
      for (FactorNode& factor : factors_) {
        factor.appendMessages(out_.r);
        out_.changed = out_.changed || factor.lastChange() > params_.tolerance;
      }
      break;
    case MaxSumPhase::kR: {
      decision_ = variable_.decide();
      const bool converged = !q_changed_ && !any_changed;
      if (converged) status_ = AllocationStatus::Converged;
      if (converged || iteration_ == params_.max_iterations)
        beginRound(MaxSumPhase::kDecision, decision_);
      else
        startIteration();
      break;
    }
    case MaxSumPhase::kDecision:
      record(iteration_, decisions);
      done_ = true;
      break;
  }
}

AllocationResult MaxSumAgent::result() const {
  AllocationResult result;
  result.status = status_;
  result.iterations = iteration_;
  result.best_iteration = best_iteration_;
  result.assignment = graph_.toAssignment(best_);
  result.objective = evaluateAssignment(graph_.problem(), result.assignment);
  return result;
}

}  // namespace dtpp
