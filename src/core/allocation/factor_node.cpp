#include "dtpp/core/allocation/factor_node.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dtpp/core/error.hpp"

namespace dtpp {

namespace {

using Lane = std::array<double, FactorTable::kMaxCandidates>;

// For every bit i: the maxima of g over the subsets with (with_bit) and without (without_bit) i,
// in O(2^n). Level i holds the maxima of the aligned blocks of 2^i subsets; block j has bit i set
// exactly when j is odd, and pairs of level-i blocks make the level-(i + 1) blocks. Overwrites g.
void sweep(double* g, int n, double* with_bit, double* without_bit) {
  std::size_t blocks = std::size_t{1} << n;
  for (int i = 0; i < n; ++i) {
    double with = g[1], without = g[0];
    g[0] = std::max(g[0], g[1]);
    for (std::size_t j = 1; 2 * j < blocks; ++j) {
      const double even = g[2 * j], odd = g[2 * j + 1];
      without = std::max(without, even);
      with = std::max(with, odd);
      g[j] = std::max(even, odd);
    }
    with_bit[i] = with;
    without_bit[i] = without;
    blocks /= 2;
  }
}

int lowestBit(std::uint32_t mask) {
  return __builtin_ctz(mask);
}

}  // namespace

FactorNode::FactorNode(TaskId task, FactorTable table, double damping)
    : task_(task), table_(std::move(table)), damping_(damping) {
  if (!(damping >= 0.0 && damping < 1.0))
    throw std::invalid_argument("FactorNode: damping must be in [0, 1)");
  reset();
}

void FactorNode::receive(const QMessage& message) {
  if (message.task != task_)
    throw std::invalid_argument("FactorNode " + std::to_string(task_) +
                                ": q message addressed to task " + std::to_string(message.task));
  const int bit = table_.indexOf(message.agent);
  if (bit < 0)  // q messages come from peers (issue 13)
    throw ProtocolViolation("FactorNode " + std::to_string(task_) +
                            ": q message from non-candidate agent " +
                            std::to_string(message.agent));
  q_delta_[bit] = message.delta();
}

std::vector<RMessage> FactorNode::computeMessages() {
  std::vector<RMessage> out;
  out.reserve(table_.size());
  appendMessages(out);
  return out;
}

void FactorNode::appendMessages(std::vector<RMessage>& out) {
  const int n = table_.size();
  last_change_ = 0.0;
  if (n == 0) return;
  // q_{n->k}(x) = q_{n->k}(0) + delta_n x, so sum_n q_n(x_n) = const + sum_{n in S} delta_n.
  const std::size_t subsets = std::size_t{1} << n;
  g_.resize(subsets);
  g_[0] = 0.0;
  for (std::uint32_t mask = 1; mask < subsets; ++mask)
    g_[mask] = g_[mask & (mask - 1)] + q_delta_[lowestBit(mask)];
  const std::vector<double>& values = table_.values();
  for (std::size_t mask = 0; mask < subsets; ++mask) g_[mask] += values[mask];

  Lane with_bit, without_bit;
  sweep(g_.data(), n, with_bit.data(), without_bit.data());
  for (int i = 0; i < n; ++i) {
    // r_{k->i} must not contain q_{i->k} itself.
    const double fresh = (with_bit[i] - q_delta_[i]) - without_bit[i];
    const double delta = damping_ * r_delta_[i] + (1.0 - damping_) * fresh;
    last_change_ = std::max(last_change_, std::abs(delta - r_delta_[i]));
    r_delta_[i] = delta;
    out.push_back(RMessage{task_, table_.candidates()[i], 0.5 * delta, -0.5 * delta});
  }
}

double FactorNode::value(const std::vector<AgentId>& committed) const {
  return table_.value(table_.maskOf(committed));
}

void FactorNode::reset() {
  q_delta_.assign(table_.size(), 0.0);
  r_delta_.assign(table_.size(), 0.0);
  last_change_ = 0.0;
}

}  // namespace dtpp
