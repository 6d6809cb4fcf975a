// rostest node: reads every planner node's step records (the JSON Lines each planner writes with
// ~record; files, unlike a latched topic, do not depend on who started first) and checks that the
// decentralized team decided exactly what dtpp_run decides offline for the same scenario and seed.
// Parameters: ~scenario, ~seed, ~steps, ~records (comma-separated files), ~timeout (s).

#include <gtest/gtest.h>
#include <ros/ros.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dtpp/core/loop/closed_loop.hpp"
#include "dtpp/core/scenario_models.hpp"
#include "dtpp/core/task_synthesis.hpp"

namespace {

struct Record {
  int x = 0, y = 0;
  bool committed = false;
  int commitment = 0;
  std::string action;
  double expected_pure_reward = 0.0;
  bool digests_agree = false;
};
std::map<std::pair<int, int>, Record> g_records;

// Reads all complete lines of the record files; a planner writes them as it goes.
void readRecords(const std::vector<std::string>& files) {
  g_records.clear();
  for (const std::string& f : files) {
    std::ifstream in(f);
    std::string line;
    while (std::getline(in, line)) {
      const auto j = nlohmann::json::parse(line, nullptr, false);
      if (j.is_discarded() || !j.contains("robot")) continue;
      Record r;
      r.x = j["cell"][0];
      r.y = j["cell"][1];
      r.committed = !j["commitment"].is_null();
      if (r.committed) r.commitment = j["commitment"];
      r.action = j["action"];
      r.expected_pure_reward = j["expected_pure_reward"];
      r.digests_agree = j["digests_agree"];
      g_records[{j["t"].get<int>(), j["robot"].get<int>()}] = r;
    }
  }
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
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
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    readRecords(split(records));
    if (g_records.size() >= expected) break;
    ros::WallDuration(0.2).sleep();
  }
  ASSERT_EQ(g_records.size(), expected) << "not every robot reported every step in time";

  const dtpp::ScenarioModels models(sc);
  dtpp::PolicyLibrary library(models.planning, sc.world, dtpp::synthesisOptions(sc.planner));
  dtpp::ClosedLoopOptions opt;
  opt.seed = static_cast<std::uint64_t>(seed);
  opt.planner = dtpp::plannerOptions(sc.planner);
  dtpp::ClosedLoop loop(sc, models.planning, models.execution, library, opt);
  int compared = 0;
  loop.run(steps, [&](const dtpp::TraceStep& r) {
    for (const dtpp::TraceRobot& robot : r.robots) {
      const Record& got = g_records.at({r.t, robot.id});
      EXPECT_EQ(got.x, robot.cell.x) << "t=" << r.t << " robot " << robot.id;
      EXPECT_EQ(got.y, robot.cell.y) << "t=" << r.t << " robot " << robot.id;
      EXPECT_EQ(got.committed, robot.commitment.has_value())
          << "t=" << r.t << " robot " << robot.id;
      if (robot.commitment) EXPECT_EQ(got.commitment, *robot.commitment) << "t=" << r.t;
      EXPECT_EQ(got.action, dtpp::gridActionName(robot.next_action))
          << "t=" << r.t << " robot " << robot.id;
      EXPECT_EQ(got.expected_pure_reward, r.expected_pure_reward) << "t=" << r.t;
      EXPECT_TRUE(got.digests_agree) << "t=" << r.t << " robot " << robot.id;
      ++compared;
    }
  });
  EXPECT_EQ(compared, static_cast<int>(expected));
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "step_checker");
  return RUN_ALL_TESTS();
}
