#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "dtpp/core/synthesis.hpp"
#include "model_fixtures.hpp"

namespace dtpp {
namespace {

double binomialPmf(int n, int k, double q) {
  return std::exp(std::lgamma(n + 1) - std::lgamma(k + 1) - std::lgamma(n - k + 1)) *
         std::pow(q, k) * std::pow(1 - q, n - k);
}

// Corridor of L + 1 cells, goal at the far end, moves succeed with q. The optimal robot moves while
// 0 < distance <= steps left, so V_G = P(Bin(H, q) >= L) and the expected cost is the expected
// number of steps t < H at which it is still moving. The closed form is for a strict maximum of
// V_G (reach_tolerance 0); with the default tolerance V_G may give up at most 1e-9 per step.
TEST(MdpSolver, CorridorClosedForm) {
  const int L = 6;
  const double q = 0.9;
  const GridWorld w = test::gridFromRows({std::string(L + 1, '.')});
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  for (int H : {4, 6, 7, 10, 15}) {
    SynthesisOptions strict;
    strict.reach_tolerance = 0.0;
    const auto policy = synthesizeMdpPolicy(m, {w.stateOf({L, 0})}, H, strict);
    const auto tolerant = synthesizeMdpPolicy(m, {w.stateOf({L, 0})}, H);
    double reach = 0.0;
    for (int k = L; k <= H; ++k) reach += binomialPmf(H, k, q);
    double cost = 0.0;
    for (int t = 0; t < H; ++t)
      for (int k = std::max(0, L - (H - t)); k < L && k <= t; ++k) cost += binomialPmf(t, k, q);
    const PolicyValue v = policy->evaluate(H, w.stateOf({0, 0}), Belief::Ones(1));
    EXPECT_NEAR(v.reach_probability, reach, 1e-12) << "H=" << H;
    EXPECT_NEAR(-v.value_cost, cost, 1e-12) << "H=" << H;
    EXPECT_EQ(v.action, H >= L ? grid_action::kEast : grid_action::kIdle);
    const PolicyValue vt = tolerant->evaluate(H, w.stateOf({0, 0}), Belief::Ones(1));
    EXPECT_NEAR(vt.reach_probability, reach, H * 1e-9) << "H=" << H;
  }
}

// Random small MDP (3 states + goal, 3 actions, action 2 idle) solved by enumerating every
// deterministic time-dependent policy.
struct RandomMdp {
  Momdp m;
  explicit RandomMdp(std::mt19937_64& rng) : m(4, 1, 3, 1, 2) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<std::vector<double>> cost(4, std::vector<double>(3, 0.0));
    for (StateId s = 0; s < 4; ++s) {
      for (ActionId a = 0; a < 2; ++a) {
        Distribution d;
        double z = 0.0;
        for (StateId t = 0; t < 4; ++t)
          if (u(rng) < 0.5) {
            d.push_back({t, u(rng)});
            z += d.back().probability;
          }
        if (d.empty()) d.push_back({s, z = 1.0});
        for (auto& o : d) o.probability /= z;
        m.setStateTransition(s, a, 0, d);
        cost[s][a] = std::round(u(rng) * 4) / 4;  // ties on purpose
      }
      m.setStateTransition(s, 2, 0, {{s, 1.0}});
      m.setEnvTransition(s, 0, 0, {{0, 1.0}});
      m.setObservation(s, 0, 0, {{0, 1.0}});
    }
    m.setCost([cost](StateId s, ActionId a, StateId, ObsId) { return cost[s][a]; });
    m.finalize();
  }
};

std::pair<double, double> evaluatePolicy(const Momdp& m, const std::vector<int>& pol, int H, int h,
                                         StateId s) {
  if (s == 0) return {1.0, 0.0};
  if (h == 0) return {0.0, 0.0};
  const ActionId a = pol[(h - 1) * 4 + s];
  double g = 0.0, j = -m.cost(s, a, s, 0);
  for (const Outcome& o : m.stateTransition(s, a, 0)) {
    const auto [vg, vj] = evaluatePolicy(m, pol, H, h - 1, o.index);
    g += o.probability * vg;
    j += o.probability * vj;
  }
  return {g, j};
}

TEST(MdpSolver, MatchesEnumerationOfAllPolicies) {
  std::mt19937_64 rng(11);
  const int H = 3;
  for (int trial = 0; trial < 40; ++trial) {
    RandomMdp r(rng);
    const auto policy = synthesizeMdpPolicy(r.m, {0}, H);
    for (StateId s0 = 1; s0 < 4; ++s0) {
      double best_g = -1, best_j = 0;
      std::vector<int> pol(H * 4, 0);
      std::vector<std::pair<double, double>> all;
      const int free_entries = H * 3;  // the goal's actions never matter
      for (int code = 0; code < std::pow(3, free_entries); ++code) {
        int c = code;
        for (int h = 0; h < H; ++h)
          for (StateId s = 1; s < 4; ++s) {
            pol[h * 4 + s] = c % 3;
            c /= 3;
          }
        all.push_back(evaluatePolicy(r.m, pol, H, H, s0));
        best_g = std::max(best_g, all.back().first);
      }
      bool first = true;
      for (const auto& [g, j] : all)
        if (g >= best_g - 1e-9 && (first || j > best_j)) {
          best_j = j;
          first = false;
        }
      const PolicyValue v = policy->evaluate(H, s0, Belief::Ones(1));
      EXPECT_NEAR(v.reach_probability, best_g, 1e-12) << "trial " << trial << " s0 " << s0;
      EXPECT_NEAR(v.value_cost, best_j, 1e-9) << "trial " << trial << " s0 " << s0;
    }
  }
}

// Monte Carlo rollouts of the synthesized policy in the planning model (10% move failure).
TEST(MdpSolver, MonteCarloRolloutsMatchTheValues) {
  const GridWorld w = test::gridFromRows({"......", ".##.#.", "......", ".#.##.", "......"});
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  const StateId goal = w.stateOf({5, 0}), start = w.stateOf({0, 4});
  const int H = 11;
  const auto policy = synthesizeMdpPolicy(m, {goal}, H);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 40000;
  int reached = 0;
  double cost_sum = 0.0, cost_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    StateId s = start;
    double c = 0.0;
    bool hit = s == goal;
    for (int h = H; h > 0 && !hit; --h) {
      const ActionId a = policy->evaluate(h, s, Belief::Ones(1)).action;
      c += m.cost(s, a, s, 0);
      double x = u(rng);
      for (const Outcome& o : m.stateTransition(s, a, 0))
        if ((x -= o.probability) <= 0.0) {
          s = o.index;
          break;
        }
      hit = s == goal;
    }
    reached += hit;
    cost_sum += c;
    cost_sq += c * c;
  }
  const PolicyValue v = policy->evaluate(H, start, Belief::Ones(1));
  const double p = v.reach_probability, mean = cost_sum / n;
  const double sd_cost = std::sqrt(cost_sq / n - mean * mean);
  // 4.5 standard errors: a false failure has probability below 1e-5.
  EXPECT_NEAR(static_cast<double>(reached) / n, p, 4.5 * std::sqrt(p * (1 - p) / n));
  EXPECT_NEAR(mean, -v.value_cost, 4.5 * sd_cost / std::sqrt(n));
  EXPECT_GT(p, 0.3);
  EXPECT_LT(p, 0.99);
}

TEST(MdpSolver, UnreachableGoalGivesZeroAndIdle) {
  const GridWorld w = test::gridFromRows({"...#.", "...#.", "...#."});
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  const auto policy = synthesizeMdpPolicy(m, {w.stateOf({4, 1})}, 12);
  for (int h = 0; h <= 12; ++h)
    for (int x = 0; x < 3; ++x) {
      const PolicyValue v = policy->evaluate(h, w.stateOf({x, 1}), Belief::Ones(1));
      EXPECT_EQ(v.reach_probability, 0.0);
      EXPECT_EQ(v.value_cost, 0.0);
      EXPECT_EQ(v.action, grid_action::kIdle);
    }
}

TEST(MdpSolver, ValuesAreProbabilitiesAndGoalIsAbsorbing) {
  const GridWorld w = test::gridFromRows({"........", ".#.##...", "........"});
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  const StateId goal = w.stateOf({7, 2});
  const auto policy = synthesizeMdpPolicy(m, {goal}, 20);
  for (int h = 0; h <= 20; ++h)
    for (StateId s = 0; s < m.numStates(); ++s) {
      const PolicyValue v = policy->evaluate(h, s, Belief::Ones(1));
      EXPECT_GE(v.reach_probability, 0.0);
      EXPECT_LE(v.reach_probability, 1.0);
      EXPECT_LE(v.value_cost, 0.0);
    }
  const PolicyValue g = policy->evaluate(5, goal, Belief::Ones(1));
  EXPECT_EQ(g.reach_probability, 1.0);
  EXPECT_EQ(g.action, grid_action::kIdle);
  EXPECT_THROW(policy->evaluate(21, goal, Belief::Ones(1)), std::out_of_range);
}

}  // namespace
}  // namespace dtpp
