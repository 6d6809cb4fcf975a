#include "dtpp/core/allocation/variable_node.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "dtpp/core/error.hpp"

namespace dtpp {

VariableNode::VariableNode(AgentId agent, std::vector<VariableOption> options, double damping)
    : agent_(agent), options_(std::move(options)), damping_(damping) {
  if (!(damping >= 0.0 && damping < 1.0))
    throw std::invalid_argument("VariableNode: damping must be in [0, 1)");
  std::sort(options_.begin(), options_.end(),
            [](const VariableOption& a, const VariableOption& b) { return a.task < b.task; });
  for (size_t j = 1; j < options_.size(); ++j)
    if (options_[j - 1].task == options_[j].task)
      throw std::invalid_argument("VariableNode: task " + std::to_string(options_[j].task) +
                                  " listed twice for agent " + std::to_string(agent));
  reset();
}

std::vector<TaskId> VariableNode::tasks() const {
  std::vector<TaskId> out;
  for (const VariableOption& o : options_) out.push_back(o.task);
  return out;
}

int VariableNode::optionIndex(TaskId task) const {
  auto it = std::lower_bound(options_.begin(), options_.end(), task,
                             [](const VariableOption& o, TaskId t) { return o.task < t; });
  if (it == options_.end() || it->task != task) return -1;
  return static_cast<int>(it - options_.begin());
}

void VariableNode::receive(const RMessage& message) {
  if (message.agent != agent_)
    throw std::invalid_argument("VariableNode " + std::to_string(agent_) +
                                ": r message addressed to agent " + std::to_string(message.agent));
  const int j = optionIndex(message.task);
  if (j < 0)  // r messages come from peers (issue 13)
    throw ProtocolViolation("VariableNode " + std::to_string(agent_) + ": r message from task " +
                            std::to_string(message.task) + " which is not in M^i");
  rho_[j] = message.delta();
}

std::vector<QMessage> VariableNode::computeMessages() {
  std::vector<QMessage> out;
  out.reserve(options_.size());
  appendMessages(out);
  return out;
}

void VariableNode::appendMessages(std::vector<QMessage>& out) {
  // U(m) = u(m) + rho_m (rho_empty = u_empty = 0) is the summed r up to a constant; q_{i->k}
  // leaves out r_{k->i}, so "chose k" scores u(k) and "did not" scores the best other value.
  const double lowest = -std::numeric_limits<double>::infinity();
  double best = lowest, second = lowest;
  int best_index = -1;
  for (size_t j = 0; j < options_.size(); ++j) {
    const double score = options_[j].preference + rho_[j];
    if (score > best) {
      second = best;
      best = score;
      best_index = static_cast<int>(j);
    } else if (score > second) {
      second = score;
    }
  }
  last_change_ = 0.0;
  for (size_t j = 0; j < options_.size(); ++j) {
    const double other = std::max(0.0, static_cast<int>(j) == best_index ? second : best);
    const double fresh = options_[j].preference - other;
    const double delta = damping_ * q_delta_[j] + (1.0 - damping_) * fresh;
    last_change_ = std::max(last_change_, std::abs(delta - q_delta_[j]));
    q_delta_[j] = delta;
    out.push_back(QMessage{agent_, options_[j].task, 0.5 * delta, -0.5 * delta});
  }
}

std::optional<TaskId> VariableNode::decide() const {
  std::optional<TaskId> choice;
  double best = 0.0;
  for (size_t j = 0; j < options_.size(); ++j) {
    const double score = options_[j].preference + rho_[j];
    if (score > best) {
      best = score;
      choice = options_[j].task;
    }
  }
  return choice;
}

void VariableNode::reset() {
  rho_.assign(options_.size(), 0.0);
  q_delta_.assign(options_.size(), 0.0);
  last_change_ = 0.0;
}

}  // namespace dtpp
