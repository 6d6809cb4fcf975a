#include "dtpp/core/allocation/allocation_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dtpp/core/error.hpp"
#include "dtpp/core/expected_reward.hpp"

namespace dtpp {
namespace {

AllocationProblem valid() {
  AllocationProblem p;
  p.agents = {1, 2, 3};
  p.tasks.push_back({1, {0, 10, 18}, {3}, {{1, 0.7, -3.5}, {2, 0.4, -1.0}}});
  p.tasks.push_back({2, {0, 5, 5}, {}, {{2, 0.9, -2.0}}});
  return p;
}

// The InputError for `p` must name this field.
void expectFieldError(const AllocationProblem& p, const std::string& field) {
  try {
    validateProblem(p, "unit.json");
    FAIL() << "no error for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "unit.json");
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

TEST(AllocationProblem, ValidationNamesTheField) {
  EXPECT_NO_THROW(validateProblem(valid(), "unit.json"));
  AllocationProblem p = valid();
  p.agents.push_back(1);
  expectFieldError(p, "agents[3]");
  p = valid();
  p.tasks[1].id = 1;
  expectFieldError(p, "tasks[1].id");
  p = valid();
  p.tasks[0].reward.clear();
  expectFieldError(p, "tasks[0].reward");
  p = valid();
  p.tasks[0].reward[1] = std::numeric_limits<double>::quiet_NaN();
  expectFieldError(p, "tasks[0].reward[1]");
  p = valid();
  p.tasks[0].arrived = {9};
  expectFieldError(p, "tasks[0].arrived[0]");
  p = valid();
  p.tasks[0].arrived = {3, 3};
  expectFieldError(p, "tasks[0].arrived[1]");
  p = valid();
  p.tasks[0].candidates[1].agent = 7;
  expectFieldError(p, "tasks[0].candidates[1].agent");
  p = valid();
  p.tasks[0].candidates[1].agent = 1;
  expectFieldError(p, "tasks[0].candidates[1].agent");
  p = valid();
  p.tasks[0].candidates[1].agent = 3;  // arrived at this task
  expectFieldError(p, "tasks[0].candidates[1].agent");
  p = valid();
  p.tasks[1].candidates[0].reach_probability = 1.5;
  expectFieldError(p, "tasks[1].candidates[0].reach_probability");
  p = valid();
  p.tasks[1].candidates[0].reach_probability = -0.1;
  expectFieldError(p, "tasks[1].candidates[0].reach_probability");
  p = valid();
  p.tasks[1].candidates[0].value_cost = 0.5;
  expectFieldError(p, "tasks[1].candidates[0].value_cost");
  p = valid();
  p.tasks[1].candidates[0].value_cost = -std::numeric_limits<double>::infinity();
  expectFieldError(p, "tasks[1].candidates[0].value_cost");
}

TEST(AllocationProblem, EvaluateIsTheSumOfExpectedPureRewards) {
  const AllocationProblem p = valid();
  // Agent 3 arrived at task 1: certain arrival, shifts the reward vector by one.
  const double task1 = expectedPureReward({0, 10, 18}, {0.7}, {-3.5}, 1);
  EXPECT_NEAR(task1, 10 + 0.7 * 8 - 3.5, 1e-12);
  const double task2 = 0.9 * 5 - 2.0;
  EXPECT_NEAR(evaluateAssignment(p, {{1, 1}, {2, 2}, {3, std::nullopt}}), task1 + task2, 1e-12);
  EXPECT_NEAR(evaluateAssignment(p, {}), 10.0, 1e-12);  // nobody committed: r_1 of task 1
  EXPECT_THROW(evaluateAssignment(p, {{1, 2}}), std::invalid_argument);  // not a candidate
  EXPECT_THROW(evaluateAssignment(p, {{9, std::nullopt}}), std::invalid_argument);
  EXPECT_THROW(evaluateAssignment(p, {{1, 7}}), std::invalid_argument);
}

TEST(AllocationProblem, SortScaleAndCycles) {
  AllocationProblem p = valid();
  std::swap(p.tasks[0], p.tasks[1]);
  std::swap(p.tasks[1].candidates[0], p.tasks[1].candidates[1]);
  p.agents = {3, 1, 2};
  sortProblem(p);
  EXPECT_EQ(p.agents, (std::vector<AgentId>{1, 2, 3}));
  EXPECT_EQ(p.tasks[0].id, 1);
  EXPECT_EQ(p.tasks[0].candidates[0].agent, 1);
  EXPECT_DOUBLE_EQ(problemScale(p), 18.0);
  EXPECT_TRUE(isAcyclic(p));                        // 1 - T1 - 2 - T2 is a path
  p.tasks[1].candidates.push_back({1, 0.5, -1.0});  // 1 - T1 - 2 - T2 - 1
  EXPECT_FALSE(isAcyclic(p));
}

}  // namespace
}  // namespace dtpp
