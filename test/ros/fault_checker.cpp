// rostest node for the fault tests (issue 6 item 5): collects every planner's StepRecord
// (/dtpp/steps) and status (/dtpp/planner_status, JSON) and the simulator's observations (the
// true cells), then checks that
//  - every planner expected to finish did, without digest mismatches;
//  - at every step all reporting planners agree on the member set and hold the same digests, and
//    every member reported the step;
//  - zero vertex and swap collisions happened in the true world;
//  - ~dead (if >= 0) left the team, never moved again (unless ~rejoin) and its tasks went to the
//    others; with ~rejoin it is a member again later;
//  - ~exact: the records equal dtpp_run's on the same scenario and seed;
//  - ~expect_fuzz: every planner counted dropped buffers on every channel.
// Parameters: ~scenario, ~seed (1), ~steps (10), ~timeout (s, 150), ~dead (-1), ~rejoin (false),
// ~exact (false), ~expect_fuzz (false).

#include <dtpp/Observation.h>
#include <dtpp/StepRecord.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>

#include "dtpp/comm/team_channel.hpp"
#include "record_check.hpp"

namespace {

std::mutex g_mutex;
std::map<std::pair<int, int>, dtpp::StepRecord> g_records;  // (step, robot)
std::map<std::pair<int, int>, nlohmann::json> g_status;     // (step, robot)
std::map<int, nlohmann::json> g_final;                      // robot -> last done status
std::map<int, std::map<int, dtpp::Cell>> g_true;            // step -> robot -> cell

void onStep(const dtpp::StepRecord::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_records[{m->step, m->robot_id}] = *m;
}

void onStatus(const std_msgs::String::ConstPtr& m) {
  nlohmann::json j = nlohmann::json::parse(m->data, nullptr, false);
  if (j.is_discarded() || !j.contains("robot")) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  const int robot = j["robot"].get<int>();
  if (j["done"].get<bool>())
    g_final[robot] = j;
  else
    g_status[{j["step"].get<int>(), robot}] = j;
}

void onObservation(const dtpp::Observation::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_true[m->step + 1][m->robot_id] = {m->cell.x, m->cell.y};
}

std::vector<int> members(const nlohmann::json& j) {
  return j["members"].get<std::vector<int>>();
}

TEST(FaultChecker, TeamSurvivesAgreesAndNeverCollides) {
  ros::NodeHandle nh, pnh("~");
  std::string path;
  int seed = 1, steps = 10, dead = -1;
  double timeout = 150.0;
  bool rejoin = false, exact = false, expect_fuzz = false;
  ASSERT_TRUE(pnh.getParam("scenario", path));
  pnh.getParam("seed", seed);
  pnh.getParam("steps", steps);
  pnh.getParam("timeout", timeout);
  pnh.getParam("dead", dead);
  pnh.getParam("rejoin", rejoin);
  pnh.getParam("exact", exact);
  pnh.getParam("expect_fuzz", expect_fuzz);
  const dtpp::Scenario sc = dtpp::loadScenario(path);
  std::vector<ros::Subscriber> subs;
  subs.push_back(nh.subscribe("/dtpp/steps", 5000, onStep));
  subs.push_back(nh.subscribe("/dtpp/planner_status", 5000, onStatus));
  std::set<int> finishers;
  for (const dtpp::AgentSpec& a : sc.agents) {
    subs.push_back(
        nh.subscribe("/robot_" + std::to_string(a.id) + "/observation", 5000, onObservation));
    if (a.id != dead || rejoin) finishers.insert(a.id);
    std::lock_guard<std::mutex> lock(g_mutex);
    g_true[0][a.id] = a.start;
  }
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    {
      std::lock_guard<std::mutex> lock(g_mutex);
      bool all = true;
      for (int id : finishers) all = all && g_final.count(id);
      if (all) break;
    }
    ros::WallDuration(0.02).sleep();
  }
  ros::WallDuration(0.5).sleep();  // last observations
  ros::spinOnce();
  std::lock_guard<std::mutex> lock(g_mutex);

  // Finished, without digest mismatches.
  for (int id : finishers) {
    ASSERT_TRUE(g_final.count(id)) << "planner " << id << " did not finish in time";
    EXPECT_EQ(g_final[id]["digest_mismatches"].get<int>(), 0) << "planner " << id;
  }

  // Agreement at every step.
  std::map<int, std::vector<int>> view;
  for (int t = 0; t <= steps; ++t) {
    const nlohmann::json* first = nullptr;
    for (const auto& [key, j] : g_status) {
      if (key.first != t) continue;
      if (!first) {
        first = &j;
        view[t] = members(j);
      }
      EXPECT_EQ(members(j), view[t]) << "t=" << t << " robot " << key.second;
      EXPECT_EQ(j["task_digest"], (*first)["task_digest"]) << "t=" << t << " robot " << key.second;
      EXPECT_EQ(j["state_digest"], (*first)["state_digest"])
          << "t=" << t << " robot " << key.second;
      EXPECT_TRUE(j["digests_agree"].get<bool>()) << "t=" << t << " robot " << key.second;
    }
    ASSERT_TRUE(first) << "nobody reported step " << t;
    for (int a : view[t]) {
      if (a == dead && !g_status.count({t, a})) continue;  // died at this step after committing
      EXPECT_TRUE(g_status.count({t, a})) << "member " << a << " did not report step " << t;
      EXPECT_TRUE(g_records.count({t, a})) << "member " << a << " has no StepRecord at " << t;
    }
  }

  // The true world: no vertex or swap collision at any completed step.
  int vertex = 0, swap = 0;
  for (auto it = g_true.begin(); it != g_true.end(); ++it) {
    for (auto a = it->second.begin(); a != it->second.end(); ++a)
      for (auto b = std::next(a); b != it->second.end(); ++b) vertex += a->second == b->second;
    auto next = std::next(it);
    if (next == g_true.end() || next->first != it->first + 1) continue;
    for (const auto& [a, ca] : it->second)
      for (const auto& [b, cb] : it->second)
        if (a < b && ca != cb && next->second.count(a) && next->second.count(b) &&
            next->second.at(a) == cb && next->second.at(b) == ca)
          ++swap;
  }
  EXPECT_EQ(vertex, 0);
  EXPECT_EQ(swap, 0);
  EXPECT_GE(g_true.size(), static_cast<size_t>(steps)) << "too few observed steps";

  if (dead >= 0) {
    int left = -1, back = -1;
    for (const auto& [t, v] : view) {
      const bool in = std::find(v.begin(), v.end(), dead) != v.end();
      if (!in && left < 0) left = t;
      if (in && left >= 0 && back < 0) back = t;
    }
    ASSERT_GE(left, 0) << "robot " << dead << " never left the team";
    if (rejoin) {
      EXPECT_GT(back, left) << "robot " << dead << " was not re-admitted";
      for (const auto& [t, v] : view) {
        if (back >= 0 && t >= back) {
          EXPECT_NE(std::find(v.begin(), v.end(), dead), v.end()) << "t=" << t;
        }
      }
    } else {
      for (const auto& [t, v] : view) {
        if (t >= left) {
          EXPECT_EQ(std::find(v.begin(), v.end(), dead), v.end()) << "t=" << t;
        }
      }
      for (const auto& [t, cells] : g_true) {
        if (t > left && cells.count(dead) && g_true.count(left) && g_true[left].count(dead)) {
          EXPECT_EQ(cells.at(dead), g_true[left].at(dead)) << "robot " << dead << " moved, t=" << t;
        }
      }
    }
    int committed = 0;
    for (const auto& [key, r] : g_records)
      if (key.first > left && key.second != dead && r.committed) ++committed;
    EXPECT_GT(committed, 0) << "nobody took a task after robot " << dead << " left";
  }

  if (expect_fuzz) {
    for (const auto& [id, j] : g_final)
      for (dtpp::TeamChannel c : dtpp::kAllTeamChannels) {
        const auto& ch = j["channels"][dtpp::teamChannelSuffix(c)];
        const auto dropped = ch["dropped_malformed"].get<std::uint64_t>() +
                             ch["dropped_foreign_team"].get<std::uint64_t>() +
                             ch["dropped_bad_fingerprint"].get<std::uint64_t>() +
                             ch["dropped_out_of_range"].get<std::uint64_t>();
        EXPECT_GT(dropped, 0u) << "planner " << id << " dropped nothing on "
                               << dtpp::teamChannelSuffix(c);
        EXPECT_GT(ch["dropped_malformed"].get<std::uint64_t>(), 0u)
            << "planner " << id << " " << dtpp::teamChannelSuffix(c);
      }
    EXPECT_EQ(g_final.size(), sc.agents.size());
  }

  if (exact) {
    dtpp::test::RecordedDecisions recorded;
    for (const auto& [key, m] : g_records) {
      dtpp::test::RecordedDecision& d = recorded[key];
      d.cell = {m.cell.x, m.cell.y};
      if (m.committed) d.commitment = m.commitment;
      d.action = m.action;
      d.expected_pure_reward = m.expected_pure_reward;
      d.digests_agree = m.digests_agree;
    }
    // Agreement is asserted above on every planner's status, step by step.
    dtpp::test::OfflineCompareOptions compare;
    compare.check_digests = false;
    dtpp::test::expectOfflineDecisions(sc, static_cast<std::uint64_t>(seed), steps, recorded,
                                       compare);
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "fault_checker");
  return RUN_ALL_TESTS();
}
