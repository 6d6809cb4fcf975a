// rostest node for the physics simulator. It reads the planners' step records (the JSON Lines
// each planner_node writes with ~record: files, unlike a topic, do not depend on who started
// first) and listens to the simulator's contact reports (/dtpp/contacts) and running totals
// (/dtpp/contact_summary, latched, published at every completed step), then checks that
//  - the decentralized team over the physics decided exactly what dtpp_run decides offline,
//  - the physics reported no robot-robot contact (and no fall, no late step),
//  - the bodies stayed in their state boxes C (within ~max_state_box_violation),
//  - the simulation made progress: every planning step completed in the physics, simulated time
//    advanced with every completion, and the robots moved from cell to cell.
// How fast it ran (real-time factors) is reported as test properties and printed, never asserted:
// that depends on the machine's load; the figures live in bench/RESULTS.md.
// Parameters: ~scenario, ~seed, ~steps, ~records (comma-separated files), ~timeout (wall s, times
// DTPP_TEST_TIME_SCALE), ~max_state_box_violation (m).

#include <dtpp/Contact.h>
#include <dtpp/ContactSummary.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cstdio>
#include <mutex>

#include "checker_wait.hpp"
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
  std::vector<Completion> completions;  // every summary that completed a new step
};

Live g_live;
dtpp::test::RecordedDecisions g_records;
dtpp::Scenario g_scenario;
int g_seed = 1, g_steps = 10;
double g_max_violation = 0.05;
bool g_complete = false;
double g_collect_wall = 0.0;

void onContact(const dtpp::Contact::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(g_live.mutex);
  g_live.contacts.push_back(*m);
}

void onSummary(const dtpp::ContactSummary::ConstPtr& m) {
  const ros::WallTime now = ros::WallTime::now();
  std::lock_guard<std::mutex> lock(g_live.mutex);
  ++g_live.summaries;
  if (m->steps_completed > g_live.summary.steps_completed)
    g_live.completions.push_back({now, m->sim_time, m->steps_completed});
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
    pnh.getParam("max_state_box_violation", g_max_violation);
    g_scenario = dtpp::loadScenario(path);
    std::vector<ros::Subscriber> subs;
    subs.push_back(nh.subscribe("/dtpp/contacts", 1000, onContact));
    subs.push_back(nh.subscribe("/dtpp/contact_summary", 100, onSummary));
    const size_t expected = (g_steps + 1) * g_scenario.agents.size();
    const ros::WallTime start = ros::WallTime::now();
    const std::vector<std::string> files = dtpp::test::splitList(records);
    // Records are files and the summary is latched: neither depends on who started first.
    g_complete = dtpp::test::spinUntil(
        [&] {
          g_records = dtpp::test::readRecordFiles(files);
          std::lock_guard<std::mutex> lock(g_live.mutex);
          return g_records.size() >= expected && g_live.summary.steps_completed >= g_steps;
        },
        timeout, 0.2);
    g_collect_wall = (ros::WallTime::now() - start).toSec();
  }

  void SetUp() override {
    ASSERT_TRUE(g_complete) << "waited " << g_collect_wall << " s for " << g_steps + 1
                            << " records per robot and " << g_steps
                            << " completed steps in /dtpp/contact_summary; got " << g_records.size()
                            << " records, " << g_live.summary.steps_completed << " steps";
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

TEST_F(SegwayPhysics, SimulationMadeProgress) {
  const dtpp::ContactSummary& sum = g_live.summary;
  EXPECT_EQ(sum.steps_completed, g_steps) << "steps completed by the physics";
  EXPECT_GT(sum.sim_time, 0.0);
  EXPECT_GT(sum.max_step_sim_time, 0.0);
  // Simulated time advanced with every completion the checker saw (at least the last one: the
  // summary is latched).
  const std::vector<Completion>& c = g_live.completions;
  ASSERT_FALSE(c.empty()) << "no /dtpp/contact_summary with a completed step arrived";
  for (size_t i = 1; i < c.size(); ++i)
    EXPECT_GT(c[i].sim, c[i - 1].sim)
        << "steps " << c[i - 1].steps_completed << ".." << c[i].steps_completed;
  // The robots moved through the world: some robot's recorded cell changed (the cells are
  // the physics' observations).
  int moves = 0;
  for (const dtpp::AgentSpec& a : g_scenario.agents)
    for (int t = 1; t <= g_steps; ++t) {
      const auto now = g_records.find({t, a.id}), before = g_records.find({t - 1, a.id});
      if (now != g_records.end() && before != g_records.end() &&
          now->second.cell != before->second.cell)
        ++moves;
    }
  EXPECT_GT(moves, 0) << "no robot ever changed cells";

  // Speed: reported, not asserted (bench/RESULTS.md holds the figures).
  const double cpu_factor = sum.physics_cpu_time > 0.0 ? sum.sim_time / sum.physics_cpu_time : 0.0;
  const double mpc_share =
      sum.physics_wall_time > 0.0 ? 100.0 * sum.mpc_wall_time / sum.physics_wall_time : 0.0;
  RecordProperty("cell_moves", moves);
  RecordProperty("sim_seconds", std::to_string(sum.sim_time));
  RecordProperty("physics_real_time_factor", std::to_string(sum.physics_real_time_factor));
  RecordProperty("cpu_real_time_factor", std::to_string(cpu_factor));
  std::printf(
      "segway_physics: %d steps, %.2f s simulated, %d cell moves; physics real-time factor "
      "%.2f wall, %.2f CPU (MPC %.0f %% of the physics wall time); checker waited %.1f s wall\n",
      sum.steps_completed, sum.sim_time, moves, sum.physics_real_time_factor, cpu_factor, mpc_share,
      g_collect_wall);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "physics_checker");
  return RUN_ALL_TESTS();
}
