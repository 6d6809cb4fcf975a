// rostest node: reads every planner node's step records (the JSON Lines each planner writes with
// ~record; files, unlike a latched topic, do not depend on who started first) and checks that the
// decentralized team decided exactly what dtpp_run decides offline for the same scenario and seed.
// Parameters: ~scenario, ~seed, ~steps, ~records (comma-separated files), ~timeout (s, times
// DTPP_TEST_TIME_SCALE), ~value_hosting (false: also check from the planners' final statuses that
// hosting was off: no robot hosted a task, every robot synthesized the same number of policies).

#include <gtest/gtest.h>
#include <ros/ros.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "checker_wait.hpp"
#include "record_check.hpp"

namespace {

// With ~value_hosting:=false every planner makes every policy itself: no robot hosts a task and
// all make the same number (with hosting on they split the tasks among them).
void expectHostingOff(const std::vector<std::string>& files, size_t robots, double timeout) {
  std::map<dtpp::AgentId, std::string> finals;
  dtpp::test::spinUntil(
      [&] {
        finals = dtpp::test::readFinalStatuses(files);
        return finals.size() >= robots;
      },
      timeout, 0.2);
  ASSERT_EQ(finals.size(), robots) << "final statuses in " << files.size() << " record files";
  std::set<int> synthesized;
  for (const auto& [robot, text] : finals) {
    const nlohmann::json status = nlohmann::json::parse(text);
    EXPECT_EQ(status.at("tasks_hosted").get<int>(), 0) << "robot " << robot;
    EXPECT_GT(status.at("policies_synthesized").get<int>(), 0) << "robot " << robot;
    synthesized.insert(status.at("policies_synthesized").get<int>());
  }
  EXPECT_EQ(synthesized.size(), 1u) << "every robot synthesized every task";
}

TEST(DecentralizedTeam, ReproducesTheOfflineLoop) {
  ros::NodeHandle nh, pnh("~");
  std::string path, records;
  int seed = 1, steps = 10;
  double timeout = 120.0;
  ASSERT_TRUE(pnh.getParam("scenario", path));
  pnh.getParam("seed", seed);
  pnh.getParam("steps", steps);
  pnh.getParam("timeout", timeout);
  ASSERT_TRUE(pnh.getParam("records", records));
  const dtpp::Scenario sc = dtpp::loadScenario(path);
  const size_t expected = (steps + 1) * sc.agents.size();
  const std::vector<std::string> files = dtpp::test::splitList(records);
  dtpp::test::RecordedDecisions recorded;
  dtpp::test::spinUntil(
      [&] {
        recorded = dtpp::test::readRecordFiles(files);
        return recorded.size() >= expected;
      },
      timeout, 0.2);
  ASSERT_EQ(recorded.size(), expected)
      << "waited " << timeout * dtpp::test::testTimeScale() << " s for " << steps + 1
      << " step records of every robot in " << records;
  dtpp::test::expectOfflineDecisions(sc, static_cast<std::uint64_t>(seed), steps, recorded);
  bool value_hosting = true;
  pnh.getParam("value_hosting", value_hosting);
  if (!value_hosting) expectHostingOff(files, sc.agents.size(), timeout);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "step_checker");
  return RUN_ALL_TESTS();
}
