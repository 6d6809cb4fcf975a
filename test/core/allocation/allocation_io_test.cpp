#include "dtpp/core/allocation/allocation_io.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "dtpp/core/allocation/random_problem.hpp"
#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

const std::string kData = std::string(DTPP_SOURCE_DIR) + "/test/data/allocation/";

TEST(AllocationIo, ParsesTheDocumentedFormat) {
  const AllocationProblem p = parseAllocationInstance(
      R"({"agents": [3, 1, 2], "tasks": [{"id": 1, "reward": [0, 10, 18], "arrived": [3],
          "candidates": [{"agent": 2, "reach_probability": 0.7, "expected_cost": 3.5},
                         {"agent": 1, "reach_probability": 1, "expected_cost": 0}]}]})",
      "inline");
  EXPECT_EQ(p.agents, (std::vector<AgentId>{1, 2, 3}));
  ASSERT_EQ(p.tasks.size(), 1u);
  EXPECT_EQ(p.tasks[0].arrived, (std::vector<AgentId>{3}));
  ASSERT_EQ(p.tasks[0].candidates.size(), 2u);
  EXPECT_EQ(p.tasks[0].candidates[0].agent, 1);
  EXPECT_DOUBLE_EQ(p.tasks[0].candidates[1].reach_probability, 0.7);
  EXPECT_DOUBLE_EQ(p.tasks[0].candidates[1].value_cost, -3.5);  // V_J = -expected_cost
}

TEST(AllocationIo, RoundTrip) {
  std::mt19937_64 rng(61);
  RandomProblemParams params;
  params.num_agents = 7;
  params.num_tasks = 4;
  params.arrived_probability = 0.5;
  for (int trial = 0; trial < 20; ++trial) {
    const AllocationProblem p = randomGeometricProblem(params, rng);
    const AllocationProblem q = parseAllocationInstance(writeAllocationInstance(p), "round trip");
    ASSERT_EQ(q.agents, p.agents);
    ASSERT_EQ(q.tasks.size(), p.tasks.size());
    for (size_t k = 0; k < p.tasks.size(); ++k) {
      EXPECT_EQ(q.tasks[k].id, p.tasks[k].id);
      EXPECT_EQ(q.tasks[k].reward, p.tasks[k].reward);
      EXPECT_EQ(q.tasks[k].arrived, p.tasks[k].arrived);
      ASSERT_EQ(q.tasks[k].candidates.size(), p.tasks[k].candidates.size());
      for (size_t j = 0; j < p.tasks[k].candidates.size(); ++j) {
        EXPECT_EQ(q.tasks[k].candidates[j].agent, p.tasks[k].candidates[j].agent);
        EXPECT_EQ(q.tasks[k].candidates[j].reach_probability,
                  p.tasks[k].candidates[j].reach_probability);  // bit-exact
        EXPECT_EQ(q.tasks[k].candidates[j].value_cost, p.tasks[k].candidates[j].value_cost);
      }
    }
  }
}

void expectError(const std::string& file, const std::string& field) {
  try {
    loadAllocationInstance(kData + file);
    FAIL() << file << ": no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), kData + file);
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

TEST(AllocationIo, ErrorsNameFileFieldAndValue) {
  expectError("bad_reach_probability.json", "tasks[0].candidates[1].reach_probability");
  expectError("unknown_field.json", "tasks[0].candidates[0].reach_probabilty");
  expectError("unknown_agent.json", "tasks[0].candidates[0].agent");
  expectError("negative_cost.json", "tasks[0].candidates[0].expected_cost");
  expectError("truncated.json", "(document)");
  expectError("does_not_exist.json", "(file)");
  EXPECT_THROW(parseAllocationInstance(R"({"agents": [1.5], "tasks": []})", "x"), InputError);
  EXPECT_THROW(parseAllocationInstance(R"({"agents": [1]})", "x"), InputError);
  EXPECT_THROW(parseAllocationInstance(R"([1, 2])", "x"), InputError);
  EXPECT_THROW(parseAllocationInstance(R"({"agents": [1], "tasks": [{"id": 1, "reward": ["a"],
      "candidates": []}]})",
                                       "x"),
               InputError);
}

TEST(AllocationIo, ResultJsonListsEveryAgent) {
  AllocationProblem p;
  p.agents = {1, 2, 10};
  AllocationResult r;
  r.assignment = {{1, 4}, {2, std::nullopt}};
  r.objective = 1.5;
  r.iterations = 3;
  r.status = AllocationStatus::Converged;
  r.upper_bound = 2.0;
  const nlohmann::json j = nlohmann::json::parse(allocationResultToJson(p, r, "maxsum"));
  EXPECT_EQ(j["assignment"]["1"], 4);
  EXPECT_TRUE(j["assignment"]["2"].is_null());
  EXPECT_TRUE(j["assignment"]["10"].is_null());
  EXPECT_EQ(j["objective"], 1.5);
  EXPECT_EQ(j["iterations"], 3);
  EXPECT_EQ(j["converged"], true);
  EXPECT_EQ(j["upper_bound"], 2.0);
  EXPECT_EQ(j["solver"], "maxsum");
  r.upper_bound.reset();
  EXPECT_FALSE(
      nlohmann::json::parse(allocationResultToJson(p, r, "greedy")).contains("upper_bound"));
}

}  // namespace
}  // namespace dtpp
