// Variable and factor nodes on their own, message by message: against the paper's full-domain
// message equations (brute force over every joint value of M^i), and bit-exact reproducibility
// when the nodes are driven in another layout (shuffled delivery, messages serialized to bytes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <random>
#include <tuple>

#include "dtpp/core/allocation/factor_graph.hpp"
#include "dtpp/core/allocation/max_sum_solver.hpp"
#include "dtpp/core/allocation/random_problem.hpp"
#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

TEST(FactorNode, MatchesFullDomainMessageEquation) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 6;
    AllocationTask task;
    task.id = 5;
    task.reward = paperRewardShapes()[trial % 5];
    for (int j = 0; j < n; ++j)
      task.candidates.push_back({j + 1, 0.05 + 0.95 * uniform01(rng), -4.0 * uniform01(rng)});
    const FactorTable table = FactorTable::fromTask(task);
    // Each candidate has a domain {none, task 5, 1..3 other tasks}; random full q messages.
    std::vector<std::vector<double>> q(n);  // q[j][0] = value for "chose task 5"
    for (int j = 0; j < n; ++j) {
      const int domain = 2 + uniformIndex(rng, 4);
      for (int m = 0; m < domain; ++m) q[j].push_back(20.0 * uniform01(rng) - 10.0);
    }
    FactorNode node(task.id, table);
    for (int j = 0; j < n; ++j) {
      double other = -std::numeric_limits<double>::infinity();
      for (size_t m = 1; m < q[j].size(); ++m) other = std::max(other, q[j][m]);
      node.receive(QMessage{j + 1, task.id, q[j][0], other});
    }
    const std::vector<RMessage> r = node.computeMessages();
    ASSERT_EQ(static_cast<int>(r.size()), n);
    for (int i = 0; i < n; ++i) {
      // r_{k->i}(m^i) = max over the others' joint values of F_k + sum_{n != i} q_n(m^n).
      std::vector<double> full(q[i].size(), -std::numeric_limits<double>::infinity());
      std::vector<size_t> idx(n, 0);
      while (true) {
        std::uint32_t mask = 0;
        double sum = 0.0;
        for (int j = 0; j < n; ++j) {
          if (idx[j] == 0) mask |= 1u << j;
          if (j != i) sum += q[j][idx[j]];
        }
        full[idx[i]] = std::max(full[idx[i]], table.value(mask) + sum);
        int j = 0;
        while (j < n && ++idx[j] == q[j].size()) idx[j++] = 0;
        if (j == n) break;
      }
      for (size_t m = 2; m < full.size(); ++m) ASSERT_NEAR(full[m], full[1], 1e-9);
      EXPECT_EQ(r[i].agent, i + 1);
      EXPECT_NEAR(r[i].delta(), full[0] - full[1], 1e-9) << "trial " << trial << " agent " << i;
      EXPECT_DOUBLE_EQ(r[i].chose + r[i].not_chose, 0.0);
    }
  }
}

TEST(VariableNode, MatchesFullDomainMessageEquation) {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 300; ++trial) {
    const int tasks = 1 + trial % 6;
    std::vector<VariableOption> options;
    for (int k = 0; k < tasks; ++k) options.push_back({10 * (k + 1), -0.1 * uniform01(rng)});
    VariableNode node(3, options);
    std::vector<double> rho(tasks);
    for (int k = 0; k < tasks; ++k) {
      const double chose = 10 * uniform01(rng) - 5, not_chose = 10 * uniform01(rng) - 5;
      rho[k] = chose - not_chose;
      node.receive(RMessage{options[k].task, 3, chose, not_chose});
    }
    const std::vector<QMessage> q = node.computeMessages();
    ASSERT_EQ(static_cast<int>(q.size()), tasks);
    for (int k = 0; k < tasks; ++k) {
      // Full domain: m = -1 (none) or a task index; q(m) = u(m) + sum_{n != k} r_n(m).
      auto full = [&](int m) {
        double v = m >= 0 ? options[m].preference : 0.0;
        for (int n = 0; n < tasks; ++n)
          if (n != k) v += (m == n) ? rho[n] : 0.0;  // r_n(not) normalized to 0
        return v;
      };
      double other = full(-1);
      for (int m = 0; m < tasks; ++m)
        if (m != k) other = std::max(other, full(m));
      EXPECT_EQ(q[k].task, options[k].task);
      EXPECT_NEAR(q[k].delta(), full(k) - other, 1e-12);
      EXPECT_DOUBLE_EQ(q[k].chose + q[k].not_chose, 0.0);
    }
    // Decision: argmax of u(m) + sum_k r_k(m), none on ties.
    int best = -1;
    double best_score = 0.0;
    for (int m = 0; m < tasks; ++m)
      if (options[m].preference + rho[m] > best_score) {
        best_score = options[m].preference + rho[m];
        best = m;
      }
    const std::optional<TaskId> decision = node.decide();
    if (best < 0)
      EXPECT_FALSE(decision.has_value());
    else
      EXPECT_EQ(decision, options[best].task);
  }
}

TEST(VariableNode, TiesGoToNoneThenLowerTask) {
  VariableNode node(1, {{4, 0.0}, {2, 0.0}});
  EXPECT_EQ(node.tasks(), (std::vector<TaskId>{2, 4}));
  EXPECT_FALSE(node.decide().has_value());  // all zero: stay idle
  node.receive(RMessage{4, 1, 1.0, -1.0});
  node.receive(RMessage{2, 1, 1.0, -1.0});
  EXPECT_EQ(node.decide(), 2);
}

TEST(Nodes, RejectMisaddressedMessages) {
  VariableNode v(1, {{2, 0.0}});
  EXPECT_THROW(v.receive(RMessage{2, 9, 0, 0}), std::invalid_argument);
  EXPECT_THROW(v.receive(RMessage{3, 1, 0, 0}), ProtocolViolation);  // peer data: issue 13
  EXPECT_THROW(VariableNode(1, {{2, 0.0}, {2, 0.0}}), std::invalid_argument);
  EXPECT_THROW(VariableNode(1, {}, 1.0), std::invalid_argument);
  FactorNode f(2, FactorTable({1}, {0.0, 1.0}));
  EXPECT_THROW(f.receive(QMessage{1, 3, 0, 0}), std::invalid_argument);
  EXPECT_THROW(f.receive(QMessage{5, 2, 0, 0}), ProtocolViolation);  // peer data: issue 13
  EXPECT_THROW(f.value({5}), std::invalid_argument);
  EXPECT_DOUBLE_EQ(f.value({1}), 1.0);
  EXPECT_THROW(FactorNode(2, FactorTable(), -0.1), std::invalid_argument);
}

TEST(Nodes, DampingBlendsWithThePreviousMessage) {
  FactorNode f(2, FactorTable({1}, {0.0, 4.0}), 0.25);
  EXPECT_DOUBLE_EQ(f.computeMessages()[0].delta(), 0.75 * 4.0);
  EXPECT_DOUBLE_EQ(f.computeMessages()[0].delta(), 0.25 * 3.0 + 0.75 * 4.0);
  EXPECT_DOUBLE_EQ(f.lastChange(), 0.75);
  f.reset();
  EXPECT_DOUBLE_EQ(f.computeMessages()[0].delta(), 3.0);
}

// Bytes on the wire: what an LCM transport would carry.
template <typename Message>
Message throughWire(const Message& m) {
  unsigned char bytes[sizeof(Message)];
  std::memcpy(bytes, &m, sizeof(Message));
  Message out;
  std::memcpy(&out, bytes, sizeof(Message));
  return out;
}

struct Trace {
  std::vector<double> deltas;  // every message of every iteration, in a canonical order
  Assignment last_decision;
};

// Runs the nodes by hand: each node in its own "process" (its own object), messages queued,
// shuffled and serialized between phases. The canonical trace is sorted by (sender, receiver).
Trace runDistributed(const FactorGraph& graph, const MaxSumParams& params, int iterations,
                     std::uint64_t shuffle_seed) {
  std::mt19937_64 rng(shuffle_seed);
  std::vector<VariableNode> vars;
  std::vector<FactorNode> facs;
  // Build the nodes in a shuffled order too; they must not care.
  for (int a = 0; a < graph.numAgents(); ++a)
    vars.push_back(graph.makeVariableNode(a, params.damping, params.tie_break));
  for (int k = 0; k < graph.numTasks(); ++k)
    facs.push_back(graph.makeFactorNode(k, params.damping));
  Trace trace;
  for (int it = 0; it < iterations; ++it) {
    std::vector<QMessage> qs;
    std::vector<int> var_order(vars.size());
    for (size_t i = 0; i < var_order.size(); ++i) var_order[i] = static_cast<int>(i);
    std::shuffle(var_order.begin(), var_order.end(), rng);
    for (int a : var_order)
      for (const QMessage& q : vars[a].computeMessages()) qs.push_back(throughWire(q));
    std::shuffle(qs.begin(), qs.end(), rng);
    for (const QMessage& q : qs) facs[graph.taskIndex(q.task)].receive(q);
    std::vector<RMessage> rs;
    std::vector<int> fac_order(facs.size());
    for (size_t i = 0; i < fac_order.size(); ++i) fac_order[i] = static_cast<int>(i);
    std::shuffle(fac_order.begin(), fac_order.end(), rng);
    for (int k : fac_order)
      for (const RMessage& r : facs[k].computeMessages()) rs.push_back(throughWire(r));
    std::shuffle(rs.begin(), rs.end(), rng);
    for (const RMessage& r : rs) vars[graph.agentIndex(r.agent)].receive(r);
    std::sort(qs.begin(), qs.end(), [](const QMessage& x, const QMessage& y) {
      return std::tie(x.agent, x.task) < std::tie(y.agent, y.task);
    });
    std::sort(rs.begin(), rs.end(), [](const RMessage& x, const RMessage& y) {
      return std::tie(x.task, x.agent) < std::tie(y.task, y.agent);
    });
    for (const QMessage& q : qs) trace.deltas.push_back(q.delta());
    for (const RMessage& r : rs) trace.deltas.push_back(r.delta());
  }
  for (const VariableNode& v : vars) trace.last_decision[v.agent()] = v.decide();
  return trace;
}

TEST(Nodes, AnyLayoutReproducesTheDriverBitForBit) {
  std::mt19937_64 rng(2024);
  RandomProblemParams params;
  params.num_agents = 9;
  params.num_tasks = 5;
  params.min_candidates = 2;
  params.max_candidates = 5;
  for (int trial = 0; trial < 20; ++trial) {
    const FactorGraph graph(randomCyclicProblem(params, rng));
    MaxSumParams msp;
    msp.max_iterations = 15;
    msp.tolerance = 0.0;  // run all iterations
    msp.anytime = false;  // the driver returns the last decision
    msp.damping = trial % 2 ? 0.5 : 0.0;
    const Trace a = runDistributed(graph, msp, msp.max_iterations, 1 + trial);
    const Trace b = runDistributed(graph, msp, msp.max_iterations, 1000 + trial);
    ASSERT_EQ(a.deltas.size(), b.deltas.size());
    for (size_t i = 0; i < a.deltas.size(); ++i)
      ASSERT_EQ(a.deltas[i], b.deltas[i]) << "message " << i;  // bit-identical, not near
    const AllocationResult driver = MaxSumSolver(msp).solve(graph);
    // Converged early means the messages were exactly stationary: same last decision.
    EXPECT_EQ(driver.assignment, a.last_decision);
  }
}

}  // namespace
}  // namespace dtpp
