// rostest node: reads every planner node's step records (the JSON Lines each planner writes with
// ~record; files, unlike a latched topic, do not depend on who started first) and checks that the
// decentralized team decided exactly what dtpp_run decides offline for the same scenario and seed.
// Parameters: ~scenario, ~seed, ~steps, ~records (comma-separated files), ~timeout (s).

#include <gtest/gtest.h>
#include <ros/ros.h>

#include "record_check.hpp"

namespace {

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
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    recorded = dtpp::test::readRecordFiles(files);
    if (recorded.size() >= expected) break;
    ros::WallDuration(0.2).sleep();
  }
  ASSERT_EQ(recorded.size(), expected) << "not every robot reported every step in time";
  dtpp::test::expectOfflineDecisions(sc, static_cast<std::uint64_t>(seed), steps, recorded);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "step_checker");
  return RUN_ALL_TESTS();
}
