#include "record_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dtpp/core/scenario_models.hpp"
#include "dtpp/core/task_synthesis.hpp"

namespace dtpp::test {

std::vector<std::string> splitList(const std::string& comma_separated) {
  std::vector<std::string> out;
  std::stringstream in(comma_separated);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

RecordedDecisions readRecordFiles(const std::vector<std::string>& files) {
  RecordedDecisions out;
  for (const std::string& f : files) {
    std::ifstream in(f);
    std::string line;
    while (std::getline(in, line)) {
      const auto j = nlohmann::json::parse(line, nullptr, false);
      if (j.is_discarded() || !j.contains("robot") || !j.contains("t")) continue;
      try {
        RecordedDecision r;
        r.cell = {j.at("cell").at(0).get<int>(), j.at("cell").at(1).get<int>()};
        if (!j.at("commitment").is_null()) r.commitment = j.at("commitment").get<TaskId>();
        r.action = j.at("action").get<std::string>();
        r.expected_pure_reward = j.at("expected_pure_reward").get<double>();
        r.digests_agree = j.at("digests_agree").get<bool>();
        if (j.contains("belief")) r.belief = j.at("belief").get<std::vector<double>>();
        if (j.contains("members")) r.members = j.at("members").get<std::vector<AgentId>>();
        if (j.contains("task_digest")) r.task_digest = j.at("task_digest").get<std::int64_t>();
        if (j.contains("state_digest")) r.state_digest = j.at("state_digest").get<std::int64_t>();
        out[{j.at("t").get<Time>(), j.at("robot").get<AgentId>()}] = r;
      } catch (const nlohmann::json::exception&) {
        continue;  // not a step record
      }
    }
  }
  return out;
}

std::map<AgentId, std::string> readFinalStatuses(const std::vector<std::string>& files) {
  std::map<AgentId, std::string> out;
  for (const std::string& f : files) {
    std::ifstream in(f);
    std::string line;
    while (std::getline(in, line)) {
      const auto j = nlohmann::json::parse(line, nullptr, false);
      if (j.is_discarded() || !j.is_object() || !j.contains("robot") || !j.contains("done"))
        continue;
      if (!j["robot"].is_number_integer() || !j["done"].is_boolean() || !j["done"].get<bool>())
        continue;
      out[j["robot"].get<AgentId>()] = line;
    }
  }
  return out;
}

double testTimeScale() {
  const char* text = std::getenv("DTPP_TEST_TIME_SCALE");
  if (!text) return 1.0;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  return end != text && *end == '\0' && v > 0.0 && v < 1e6 ? v : 1.0;
}

namespace {

ClosedLoopOptions offlineOptions(const Scenario& sc, std::uint64_t seed) {
  ClosedLoopOptions opt;
  opt.seed = seed;
  opt.planner = plannerOptions(sc.planner);
  return opt;
}

// dtpp_run's closed loop on `sc` (which must outlive it) with the team seed.
struct OfflineLoop {
  OfflineLoop(const Scenario& sc, std::uint64_t seed)
      : models(sc),
        library(models.planning, sc.world, synthesisOptions(sc.planner)),
        loop(sc, models.planning, models.execution, library, offlineOptions(sc, seed)) {}
  const ScenarioModels models;
  PolicyLibrary library;
  ClosedLoop loop;
};

// dtpp_run's tasks over `steps` steps (list and generator), each at its join step max(t0, delay)
// under delayed admission when all were offered before step 0; the generator is replaced by them.
Scenario atJoinSteps(const Scenario& sc, std::uint64_t seed, int steps, int delay) {
  OfflineLoop offline(sc, seed);
  std::map<TaskId, TaskSpec> tasks;
  offline.loop.run(steps, [&](const TraceStep& r) {
    for (const TraceTask& k : r.tasks) tasks.emplace(k.task.id, k.task);
  });
  Scenario out = sc;
  out.tasks.clear();
  out.task_generator.reset();
  for (auto [id, k] : tasks) {
    k.t0 = std::max(k.t0, static_cast<Time>(delay));
    if (k.t0 < k.tf) out.tasks.push_back(k);
  }
  return out;
}

}  // namespace

OfflineComparison expectOfflineDecisions(const Scenario& given, std::uint64_t seed, int steps,
                                         const RecordedDecisions& recorded,
                                         const OfflineCompareOptions& options) {
  const Scenario sc = options.admission_delay > 0
                          ? atJoinSteps(given, seed, steps, options.admission_delay)
                          : given;
  OfflineLoop offline(sc, seed);
  OfflineComparison out;
  out.episode = offline.loop.run(steps, [&](const TraceStep& r) {
    for (const TraceRobot& robot : r.robots) {
      auto it = recorded.find({r.t, robot.id});
      if (it == recorded.end()) {
        ADD_FAILURE() << "no record t=" << r.t << " robot " << robot.id;
        continue;
      }
      const RecordedDecision& got = it->second;
      EXPECT_EQ(got.cell.x, robot.cell.x) << "t=" << r.t << " robot " << robot.id;
      EXPECT_EQ(got.cell.y, robot.cell.y) << "t=" << r.t << " robot " << robot.id;
      EXPECT_EQ(got.commitment.has_value(), robot.commitment.has_value())
          << "t=" << r.t << " robot " << robot.id;
      if (got.commitment && robot.commitment) {
        EXPECT_EQ(*got.commitment, *robot.commitment) << "t=" << r.t << " robot " << robot.id;
      }
      EXPECT_EQ(got.action, gridActionName(robot.next_action))
          << "t=" << r.t << " robot " << robot.id;
      EXPECT_EQ(got.expected_pure_reward, r.expected_pure_reward) << "t=" << r.t;
      if (options.check_digests) {
        EXPECT_TRUE(got.digests_agree) << "t=" << r.t << " robot " << robot.id;
      }
      ++out.compared;
    }
  });
  EXPECT_EQ(out.compared, static_cast<int>((steps + 1) * sc.agents.size()))
      << "decisions compared with dtpp_run";
  return out;
}

}  // namespace dtpp::test
