#include "dtpp/core/allocation/max_sum_agent.hpp"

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
      variable_(
          graph.makeVariableNode(agentIndexOrThrow(graph, self), params.damping, params.tie_break)),
      best_(graph.numAgents(), -1) {
  for (int k = 0; k < graph.numTasks(); ++k)
    if (factorHost(graph, k) == self)
      factors_.emplace(graph.taskId(k), graph.makeFactorNode(k, params.damping));
  startIteration();
}

// Round Q: this agent's q messages, and the decision of the previous iteration.
void MaxSumAgent::startIteration() {
  ++iteration_;
  out_ =
      MaxSumRound{MaxSumPhase::kQ, iteration_, false, decision_, variable_.computeMessages(), {}};
  out_.changed = variable_.lastChange() > params_.tolerance;
}

// The anytime rule on the decisions of iteration `iteration`: keep the first best.
void MaxSumAgent::record(int iteration, const std::vector<std::optional<TaskId>>* decisions) {
  if (!decisions) return;
  FactorGraph::Choice choice(graph_.numAgents(), -1);
  for (int a = 0; a < graph_.numAgents(); ++a) {
    const auto& d = (*decisions)[a];
    choice[a] = d ? graph_.taskIndex(*d) : -1;
  }
  double value = 0.0;
  try {
    value = graph_.value(choice);
  } catch (const ProtocolViolation&) {
    ++violations_;  // a peer's decision outside its options: this iteration does not count
    return;
  }
  if (!params_.anytime || value > best_value_) {
    best_value_ = value;
    best_ = choice;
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
  auto f = factors_.find(q.task);
  if (f != factors_.end()) deliverTo(f->second, q);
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
      out_ = MaxSumRound{MaxSumPhase::kR, iteration_, false, std::nullopt, {}, {}};
      for (auto& [task, factor] : factors_) {
        for (const RMessage& r : factor.computeMessages()) out_.r.push_back(r);
        out_.changed = out_.changed || factor.lastChange() > params_.tolerance;
      }
      break;
    case MaxSumPhase::kR: {
      decision_ = variable_.decide();
      const bool converged = !q_changed_ && !any_changed;
      if (converged) status_ = AllocationStatus::Converged;
      if (converged || iteration_ == params_.max_iterations)
        out_ = MaxSumRound{MaxSumPhase::kDecision, iteration_, false, decision_, {}, {}};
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
