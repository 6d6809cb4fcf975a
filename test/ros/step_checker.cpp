// rostest node: collects every planner node's StepRecord from /dtpp/steps and checks that the
// decentralized team decided exactly what dtpp_run decides offline for the same scenario and seed.
// Parameters: ~scenario, ~seed, ~steps, ~timeout (s).

#include <dtpp/StepRecord.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <map>
#include <mutex>

#include "dtpp/core/loop/closed_loop.hpp"
#include "dtpp/core/task_synthesis.hpp"

namespace {

std::map<std::pair<int, int>, dtpp::StepRecord> g_records;
std::mutex g_mutex;

void onStep(const dtpp::StepRecord::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_records[{m->step, m->robot_id}] = *m;
}

TEST(DecentralizedTeam, ReproducesTheOfflineLoop) {
  ros::NodeHandle nh, pnh("~");
  std::string path;
  int seed = 1, steps = 10;
  double timeout = 120.0;
  ASSERT_TRUE(pnh.getParam("scenario", path));
  pnh.getParam("seed", seed);
  pnh.getParam("steps", steps);
  pnh.getParam("timeout", timeout);
  const dtpp::Scenario sc = dtpp::loadScenario(path);
  ros::Subscriber sub = nh.subscribe("/dtpp/steps", 1000, onStep);
  const size_t expected = (steps + 1) * sc.agents.size();
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    {
      std::lock_guard<std::mutex> lock(g_mutex);
      if (g_records.size() >= expected) break;
    }
    ros::WallDuration(0.01).sleep();
  }
  ASSERT_EQ(g_records.size(), expected) << "not every robot reported every step in time";

  const dtpp::Momdp planning = dtpp::buildGridMomdp(sc.world, sc.model);
  dtpp::GridModelParams exec = sc.model;
  exec.move_failure_probability = 0.0;
  const dtpp::Momdp execution = dtpp::buildGridMomdp(sc.world, exec);
  dtpp::PolicyLibrary library(planning, sc.world, dtpp::synthesisOptions(sc.planner));
  dtpp::ClosedLoopOptions opt;
  opt.seed = static_cast<std::uint64_t>(seed);
  opt.planner = dtpp::plannerOptions(sc.planner);
  dtpp::ClosedLoop loop(sc, planning, execution, library, opt);
  int compared = 0;
  loop.run(steps, [&](const dtpp::TraceStep& r) {
    for (const dtpp::TraceRobot& robot : r.robots) {
      const dtpp::StepRecord& got = g_records.at({r.t, robot.id});
      EXPECT_EQ(got.cell.x, robot.cell.x) << "t=" << r.t << " robot " << robot.id;
      EXPECT_EQ(got.cell.y, robot.cell.y) << "t=" << r.t << " robot " << robot.id;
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
