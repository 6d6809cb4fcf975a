// rostest node for the physics simulator. It reads the planners' step records (the JSON Lines
// each planner_node writes with ~record: files, unlike a topic, do not depend on who started
// first) and listens to the simulator's contact reports (/dtpp/contacts) and running totals
// (/dtpp/contact_summary, latched, published at every completed step), then checks that
//  - the decentralized team over the physics decided exactly what dtpp_run decides offline,
//  - the physics reported no robot-robot contact (and no fall, no late step),
//  - the bodies stayed in their state boxes C (within ~max_state_box_violation),
//  - the run was faster than real time: the simulator's simulated time over its own CPU time is
//    above ~min_real_time_factor (the wall-clock factor between two step completions received
//    live is measured and recorded too, but depends on the machine's load).
// Parameters: ~scenario, ~seed, ~steps, ~records (comma-separated files), ~timeout (wall s),
// ~min_real_time_factor, ~max_state_box_violation (m).

#include <dtpp/Contact.h>
#include <dtpp/ContactSummary.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cstdio>
#include <mutex>

#include "record_check.hpp"

namespace {

// A step completion as the checker saw it: when it arrived and its simulated time.
struct Completion {
  ros::WallTime wall;
  double sim = 0.0;
  int steps_completed = 0;
};

// What the subscribers collect; guarded by `mutex`.
struct Live {
  std::mutex mutex;
  std::vector<dtpp::Contact> contacts;
  dtpp::ContactSummary summary;
  int summaries = 0;
  std::vector<Completion> completions;  // live ones only (not the latched first message)
};

Live g_live;
dtpp::test::RecordedDecisions g_records;
dtpp::Scenario g_scenario;
int g_seed = 1, g_steps = 10;
double g_min_rtf = 1.0, g_max_violation = 0.05;
bool g_complete = false;
double g_collect_wall = 0.0;

void onContact(const dtpp::Contact::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(g_live.mutex);
  g_live.contacts.push_back(*m);
}

void onSummary(const dtpp::ContactSummary::ConstPtr& m) {
  const ros::WallTime now = ros::WallTime::now();
  std::lock_guard<std::mutex> lock(g_live.mutex);
  // The first message may be the latched one, published long before it arrived: it counts for
  // the totals, not for timing.
  const bool live = g_live.summaries++ > 0;
  const bool new_step = m->steps_completed > g_live.summary.steps_completed;
  if (live && new_step) g_live.completions.push_back({now, m->sim_time, m->steps_completed});
  g_live.summary = *m;
}

class SegwayPhysics : public testing::Test {
 protected:
  // One run of the node graph serves every test below.
  static void SetUpTestSuite() {
    ros::NodeHandle nh, pnh("~");
    std::string path, records;
    double timeout = 170.0;
    if (!pnh.getParam("scenario", path) || !pnh.getParam("records", records)) return;
    pnh.getParam("seed", g_seed);
    pnh.getParam("steps", g_steps);
    pnh.getParam("timeout", timeout);
    pnh.getParam("min_real_time_factor", g_min_rtf);
    pnh.getParam("max_state_box_violation", g_max_violation);
    g_scenario = dtpp::loadScenario(path);
    std::vector<ros::Subscriber> subs;
    subs.push_back(nh.subscribe("/dtpp/contacts", 1000, onContact));
    subs.push_back(nh.subscribe("/dtpp/contact_summary", 100, onSummary));
    const size_t expected = (g_steps + 1) * g_scenario.agents.size();
    const ros::WallTime start = ros::WallTime::now();
    const ros::WallTime deadline = start + ros::WallDuration(timeout);
    ros::WallTime next_read = start;
    const std::vector<std::string> files = dtpp::test::splitList(records);
    while (ros::ok() && ros::WallTime::now() < deadline) {
      ros::spinOnce();
      if (ros::WallTime::now() >= next_read) {
        g_records = dtpp::test::readRecordFiles(files);
        next_read = ros::WallTime::now() + ros::WallDuration(0.2);
        std::lock_guard<std::mutex> lock(g_live.mutex);
        if (g_records.size() >= expected && g_live.summary.steps_completed >= g_steps) {
          g_complete = true;
          break;
        }
      }
      ros::WallDuration(0.005).sleep();
    }
    // Contacts published just before the last summary may still be queued: take them too.
    for (int i = 0; i < 20; ++i) {
      ros::spinOnce();
      ros::WallDuration(0.005).sleep();
    }
    g_collect_wall = (ros::WallTime::now() - start).toSec();
  }

  void SetUp() override {
    ASSERT_TRUE(g_complete) << "the run did not complete within the time-out (records: "
                            << g_records.size() << ", steps completed by the simulator: "
                            << g_live.summary.steps_completed << ")";
  }
};

TEST_F(SegwayPhysics, DecisionsEqualTheOfflineLoop) {
  const dtpp::EpisodeSummary episode =
      dtpp::test::expectOfflineDecisions(g_scenario, static_cast<std::uint64_t>(g_seed), g_steps,
                                         g_records)
          .episode;
  std::printf("segway_physics: the team (= dtpp_run) saw %d tasks, paid %d, collected %.1f\n",
              episode.tasks_seen, episode.tasks_paid, episode.collected_reward);
}

TEST_F(SegwayPhysics, NoRobotRobotContacts) {
  const dtpp::ContactSummary& sum = g_live.summary;
  int robot_robot = 0, robot_obstacle = 0;
  for (const dtpp::Contact& c : g_live.contacts) {
    if (c.kind == dtpp::Contact::ROBOT_ROBOT) {
      ++robot_robot;
      ADD_FAILURE() << "robots " << c.robot_a << " and " << c.robot_b << " touched at step "
                    << c.step << ", t = " << c.header.stamp.toSec() << " s, depth " << c.depth;
    }
    if (c.kind == dtpp::Contact::ROBOT_OBSTACLE) ++robot_obstacle;
  }
  RecordProperty("robot_robot_contacts", static_cast<int>(sum.robot_robot));
  RecordProperty("robot_obstacle_contacts", static_cast<int>(sum.robot_obstacle));
  // The summary counts every onset since the simulator started, also those before we listened.
  EXPECT_EQ(sum.robot_robot, 0u);
  EXPECT_GE(sum.robot_obstacle, static_cast<unsigned>(robot_obstacle));
  EXPECT_EQ(sum.robot_ground, 0u) << "a robot fell";
  for (size_t i = 0; i < sum.fallen.size(); ++i)
    EXPECT_FALSE(sum.fallen[i]) << "robot " << sum.robot_ids[i] << " fell";
  EXPECT_EQ(sum.late_steps, 0) << "a step completed without every robot in its box";
  std::printf(
      "segway_physics: contacts robot-robot %u (messages seen %d), robot-obstacle %u, "
      "falls %u\n",
      sum.robot_robot, robot_robot, sum.robot_obstacle, sum.robot_ground);
}

TEST_F(SegwayPhysics, BodiesStayInTheirStateBoxes) {
  const dtpp::ContactSummary& sum = g_live.summary;
  for (size_t i = 0; i < sum.state_box_violation.size(); ++i) {
    EXPECT_LE(sum.state_box_violation[i], g_max_violation) << "robot " << sum.robot_ids[i];
    std::printf("segway_physics: robot %d max C violation %.4f m, MPC fallbacks %u\n",
                sum.robot_ids[i], sum.state_box_violation[i], sum.mpc_fallbacks[i]);
  }
  RecordProperty("max_state_box_violation", std::to_string(sum.max_state_box_violation));
  std::printf("segway_physics: longest step %.2f s simulated\n", sum.max_step_sim_time);
}

TEST_F(SegwayPhysics, FasterThanRealTime) {
  const std::vector<Completion>& c = g_live.completions;
  ASSERT_GE(c.size(), 2u) << "fewer than two step completions were received live";
  const Completion& first = c.front();
  const Completion& last = c.back();
  ASSERT_EQ(last.steps_completed, g_steps);
  const double sim = last.sim - first.sim;
  const double wall = (last.wall - first.wall).toSec();
  // A measurement over a few steps only would say little.
  ASSERT_GE(last.steps_completed - first.steps_completed, g_steps / 2)
      << "the checker started listening too late";
  ASSERT_GT(wall, 0.0);
  const double factor = sim / wall;
  const dtpp::ContactSummary& sum = g_live.summary;
  const double cpu_factor = sum.physics_cpu_time > 0.0 ? sum.sim_time / sum.physics_cpu_time : 0.0;
  const double mpc_share =
      sum.physics_wall_time > 0.0 ? 100.0 * sum.mpc_wall_time / sum.physics_wall_time : 0.0;
  RecordProperty("real_time_factor", std::to_string(factor));
  RecordProperty("sim_seconds", std::to_string(sim));
  RecordProperty("wall_seconds", std::to_string(wall));
  std::printf(
      "segway_physics: steps %d..%d completed: %.2f s simulated in %.2f s wall: real-time factor "
      "%.2f (simulator's physics alone: %.2f wall, %.2f CPU; MPC %.0f %% of the physics wall "
      "time); %.2f s simulated in all; checker ran %.1f s wall\n",
      first.steps_completed, last.steps_completed, sim, wall, factor, sum.physics_real_time_factor,
      cpu_factor, mpc_share, sum.sim_time, g_collect_wall);
  // Asserted on the simulator's own CPU time: what the physics costs, independent of whatever else
  // shares the machine. With the SLSQP MPC back end it is ~13 (the wall factor ~10.6 on a 2-core
  // machine at load 2.5); the test asks for 5 to leave room for slower CI machines. With Ipopt
  // (qp_solver: ipopt) it was 1.5 to 2.3, the wall factor 1.45 to 1.88.
  RecordProperty("cpu_real_time_factor", std::to_string(cpu_factor));
  EXPECT_GT(cpu_factor, g_min_rtf) << "the simulator needs more CPU time than simulated time";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "physics_checker");
  return RUN_ALL_TESTS();
}
