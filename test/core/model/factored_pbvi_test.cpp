// The factored PBVI solver against the reference one (same belief points, same lexicographic
// rule: the values must agree up to rounding) and its determinism across thread counts.

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <memory>
#include <random>

#include "../../../src/core/model/alpha_vector_policy.hpp"
#include "dtpp/core/synthesis.hpp"
#include "model_fixtures.hpp"

namespace dtpp {
namespace {

struct Case {
  std::vector<std::string> rows;
  Cell goal;
  int horizon;
  double prior;
};

std::vector<Case> cases() {
  return {
      {{".....", ".#u#.", "....."}, {2, 2}, 6, 0.5},
      {{"..#...", "u.#.u.", "......"}, {5, 2}, 8, 0.4},
      {{"...#...", "...u...", "...#.u.", "...u...", "...#..."}, {6, 0}, 20, 0.5},
      {{"...#...", "...u...", ".u.#.u.", "...u...", "...#..."}, {6, 0}, 12, 0.5},
  };
}

// A seeded random map with uncertain cells; goal at the last free cell.
Case randomCase(int n, int uncertain, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::string> rows(n, std::string(n, '.'));
  for (auto& r : rows)
    for (char& c : r)
      if (rng() % 5 == 0) c = '#';
  rows[n - 1][0] = '.';
  rows[0][n - 1] = '.';
  for (int placed = 0; placed < uncertain;) {
    char& c = rows[rng() % n][rng() % n];
    if (c == '.') c = 'u', ++placed;
  }
  return {rows, {n - 1, n - 1}, 2 * n, 0.5};
}

// Values at the prior (a belief point of both solvers) for every (h, s). Elsewhere PBVI's alpha
// vectors are not unique: pairs tied at every belief point (within the reach tolerance, or equal
// values on symmetric paths) may be broken differently by rounding, and so differ off the points.
void expectSameValues(const Case& c, int max_points, double tol, double ref_value_tol = 1e-10) {
  const GridWorld w = test::gridFromRows(c.rows, c.prior);
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  const Belief prior = productBelief(std::vector<double>(w.numUncertain(), c.prior));
  SynthesisOptions ref, fac;
  ref.algorithm = PbviAlgorithm::kReference;
  ref.value_tolerance = ref_value_tol;
  ref.max_belief_points = fac.max_belief_points = max_points;
  const StateId goal = w.stateOf(c.goal);
  const auto p_ref = synthesizeMomdpPolicy(m, {goal}, c.horizon, prior, {}, ref);
  const auto p_fac = synthesizeMomdpPolicy(m, {goal}, c.horizon, prior, {}, fac);
  for (int h = 0; h <= c.horizon; ++h)
    for (StateId s = 0; s < m.numStates(); ++s) {
      const PolicyValue r = p_ref->evaluate(h, s, prior), f = p_fac->evaluate(h, s, prior);
      ASSERT_NEAR(r.reach_probability, f.reach_probability, tol) << "h " << h << " s " << s;
      ASSERT_NEAR(r.value_cost, f.value_cost, tol) << "h " << h << " s " << s;
    }
}

TEST(FactoredPbvi, MatchesTheReferenceSolverOnTheTestInstances) {
  for (const Case& c : cases()) expectSameValues(c, SynthesisOptions{}.max_belief_points, 1e-6);
}

// Today's solver (reference with exact value comparison, as before value_tolerance existed) on
// the instances of pbvi_test.cpp.
TEST(FactoredPbvi, MatchesTodaysSolverOnThePbviTestInstances) {
  for (int i = 0; i < 2; ++i)
    expectSameValues(cases()[i], SynthesisOptions{}.max_belief_points, 1e-6, 0.0);
}

// With every reachable belief a point both are exact, so they agree to rounding.
TEST(FactoredPbvi, MatchesTheReferenceSolverWithAllBeliefPoints) {
  for (int i = 0; i < 2; ++i) expectSameValues(cases()[i], 5000, 1e-9);
}

TEST(FactoredPbvi, MatchesTheReferenceSolverOnRandomMaps) {
  expectSameValues(randomCase(9, 2, 3), 64, 1e-6);
  expectSameValues(randomCase(11, 3, 4), 32, 1e-6);
}

// Every alpha set, byte for byte.
void expectSameBytes(const TaskPolicy& x, const TaskPolicy& y, int num_states) {
  const auto& a = dynamic_cast<const detail::AlphaVectorPolicy&>(x);
  const auto& b = dynamic_cast<const detail::AlphaVectorPolicy&>(y);
  ASSERT_EQ(a.horizon(), b.horizon());
  for (int h = 0; h <= a.horizon(); ++h)
    for (StateId s = 0; s < num_states; ++s) {
      const detail::AlphaSet &p = a.at(h, s), &q = b.at(h, s);
      ASSERT_EQ(p.action, q.action) << "h " << h << " s " << s;
      ASSERT_EQ(p.reach.size(), q.reach.size());
      ASSERT_EQ(0, std::memcmp(p.reach.data(), q.reach.data(), sizeof(double) * p.reach.size()));
      ASSERT_EQ(0, std::memcmp(p.value.data(), q.value.data(), sizeof(double) * p.value.size()));
    }
}

TEST(FactoredPbvi, BitIdenticalForAnyThreadCount) {
  const Case c = randomCase(12, 3, 9);
  const GridWorld w = test::gridFromRows(c.rows, c.prior);
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  const Belief prior = productBelief(std::vector<double>(3, 0.5));
  SynthesisOptions one, many;
  many.threads = 3;
  const StateId goal = w.stateOf(c.goal);
  const auto p1 = synthesizeMomdpPolicy(m, {goal}, c.horizon, prior, {}, one);
  const auto p3 = synthesizeMomdpPolicy(m, {goal}, c.horizon, prior, {}, many);
  expectSameBytes(*p1, *p3, m.numStates());
}

// The backup keeps its buffers per thread from one (h, s) to the next: what ran before (here a
// larger model with more environments) must not change a byte of the next policy.
TEST(FactoredPbvi, SameBytesWhateverRanBefore) {
  const Case small = cases()[0], large = randomCase(12, 3, 9);
  auto synthesize = [](const Case& c) {
    const GridWorld w = test::gridFromRows(c.rows, c.prior);
    const Momdp m = buildGridMomdp(w, GridModelParams{});
    const Belief prior = productBelief(std::vector<double>(w.numUncertain(), c.prior));
    return std::make_pair(synthesizeMomdpPolicy(m, {w.stateOf(c.goal)}, c.horizon, prior, {}, {}),
                          m.numStates());
  };
  const auto first = synthesize(small);
  synthesize(large);
  const auto again = synthesize(small);
  expectSameBytes(*first.first, *again.first, first.second);
}

// AlphaVectorPolicy::bytes() from the policy's structure: the (h, s) table plus every set that
// sits at exactly one (h, s) (put); the constant sets shared by many entries are not counted.
std::uint64_t countedBytes(const detail::AlphaVectorPolicy& p, int num_states) {
  std::map<const detail::AlphaSet*, int> uses;
  for (int h = 0; h <= p.horizon(); ++h)
    for (StateId s = 0; s < num_states; ++s) ++uses[&p.at(h, s)];
  std::uint64_t bytes = (p.horizon() + 1ull) * num_states * sizeof(std::shared_ptr<int>);
  for (const auto& [set, n] : uses)
    if (n == 1)
      bytes += (set->reach.size() + set->value.size()) * sizeof(double) +
               set->action.size() * sizeof(ActionId) + sizeof(detail::AlphaSet) + 64;
  return bytes;
}

TEST(SynthesisBudget, StopsAtTheFirstStepOverTheBudget) {
  const Case c = cases()[2];
  const GridWorld w = test::gridFromRows(c.rows, c.prior);
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  const Belief prior = productBelief(std::vector<double>(w.numUncertain(), c.prior));
  for (PbviAlgorithm algorithm : {PbviAlgorithm::kFactored, PbviAlgorithm::kReference}) {
    SynthesisOptions o;
    o.algorithm = algorithm;
    const auto full = synthesizeMomdpPolicy(m, {w.stateOf(c.goal)}, c.horizon, prior, {}, o);
    const auto& policy = dynamic_cast<const detail::AlphaVectorPolicy&>(*full);
    const std::uint64_t bytes = policy.bytes();
    EXPECT_EQ(bytes, countedBytes(policy, m.numStates()));
    o.max_policy_bytes = bytes;  // exactly enough
    EXPECT_NO_THROW(synthesizeMomdpPolicy(m, {w.stateOf(c.goal)}, c.horizon, prior, {}, o));
    o.max_policy_bytes = bytes - 1;  // over only once the last step is stored
    try {
      synthesizeMomdpPolicy(m, {w.stateOf(c.goal)}, c.horizon, prior, {}, o);
      ADD_FAILURE() << "no SynthesisBudgetExceeded";
    } catch (const SynthesisBudgetExceeded& e) {
      EXPECT_EQ(e.bytes(), bytes);
      EXPECT_NE(std::string(e.what()).find(std::to_string(c.horizon) + " of " +
                                           std::to_string(c.horizon) + " steps"),
                std::string::npos)
          << e.what();
    }
    o.max_policy_bytes = bytes / 4;  // stops early, well before the last step
    try {
      synthesizeMomdpPolicy(m, {w.stateOf(c.goal)}, c.horizon, prior, {}, o);
      ADD_FAILURE() << "no SynthesisBudgetExceeded";
    } catch (const SynthesisBudgetExceeded& e) {
      EXPECT_GT(e.bytes(), bytes / 4);
      EXPECT_LT(e.bytes(), bytes);
    }
  }
}

}  // namespace
}  // namespace dtpp
