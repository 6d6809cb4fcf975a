// rostest node for the fault tests (issue 6 item 5). It reads every planner's ~record file (JSON
// Lines: one line per step with members and digests, and a last "done" line with the final
// status; a file cannot be missed the way an early message on a latched topic can) and listens to
// the simulator's observations (the true cells; the simulator's ~wait_for_subscribers holds the
// first step until this checker is connected), then checks that
//  - every planner expected to finish did, without digest mismatches;
//  - at every step all recording planners agree on the member set and hold the same digests, and
//    every member recorded the step;
//  - zero vertex and swap collisions happened in the true world;
//  - ~dead (if >= 0) left the team, never moved again (unless ~rejoin) and its tasks went to the
//    others; with ~rejoin it is a member again later;
//  - ~exact: the records equal dtpp_run's on the same scenario and seed (with ~admission_delay
//    D > 0: on the scenario's tasks at their join steps max(t0, D), every task offered before
//    step 0);
//  - ~expect_fuzz: every planner counted dropped buffers on every channel;
//  - ~expect_drops (e.g. "dropped_replayed"): every finishing planner counted, summed over its
//    channels, at least one drop of each named counter (the attack was seen and refused).
// Parameters: ~scenario, ~records (comma-separated files), ~seed (1), ~steps (10), ~timeout (s,
// 150, times DTPP_TEST_TIME_SCALE), ~dead (-1), ~rejoin (false), ~exact (false),
// ~admission_delay (0), ~expect_fuzz (false), ~expect_drops ("", comma-separated counter names).

#include <dtpp/Observation.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>

#include "checker_wait.hpp"
#include "dtpp/comm/team_channel.hpp"
#include "record_check.hpp"

namespace {

std::mutex g_mutex;
std::map<int, std::map<int, dtpp::Cell>> g_true;  // step -> robot -> cell

void onObservation(const dtpp::Observation::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_true[m->step + 1][m->robot_id] = {m->cell.x, m->cell.y};
}

TEST(FaultChecker, TeamSurvivesAgreesAndNeverCollides) {
  ros::NodeHandle nh, pnh("~");
  std::string path, records;
  int seed = 1, steps = 10, dead = -1, admission_delay = 0;
  double timeout = 150.0;
  bool rejoin = false, exact = false, expect_fuzz = false;
  std::string expect_drops;
  ASSERT_TRUE(pnh.getParam("scenario", path));
  ASSERT_TRUE(pnh.getParam("records", records));
  pnh.getParam("seed", seed);
  pnh.getParam("steps", steps);
  pnh.getParam("timeout", timeout);
  pnh.getParam("dead", dead);
  pnh.getParam("rejoin", rejoin);
  pnh.getParam("exact", exact);
  pnh.getParam("admission_delay", admission_delay);
  pnh.getParam("expect_fuzz", expect_fuzz);
  pnh.getParam("expect_drops", expect_drops);
  const dtpp::Scenario sc = dtpp::loadScenario(path);
  const std::vector<std::string> files = dtpp::test::splitList(records);
  std::vector<ros::Subscriber> subs;
  std::set<int> finishers;
  for (const dtpp::AgentSpec& a : sc.agents) {
    subs.push_back(
        nh.subscribe("/robot_" + std::to_string(a.id) + "/observation", 5000, onObservation));
    if (a.id != dead || rejoin) finishers.insert(a.id);
    std::lock_guard<std::mutex> lock(g_mutex);
    g_true[0][a.id] = a.start;
  }
  // Wait for the planners' "done" lines, then for the observations that led to their last
  // step (published before that step could be recorded).
  std::map<int, std::string> final_lines;
  const bool finished = dtpp::test::spinUntil(
      [&] {
        final_lines = dtpp::test::readFinalStatuses(files);
        for (int id : finishers)
          if (!final_lines.count(id)) return false;
        return true;
      },
      timeout);
  for (int id : finishers)
    ASSERT_TRUE(final_lines.count(id))
        << "planner " << id << " wrote no final status (\"done\") to its record within "
        << timeout * dtpp::test::testTimeScale() << " s (records: " << records << ")";
  ASSERT_TRUE(finished);
  const bool observed = dtpp::test::spinUntil(
      [&] {
        std::lock_guard<std::mutex> lock(g_mutex);
        if (!g_true.count(steps)) return false;
        for (int id : finishers)
          if (!g_true[steps].count(id)) return false;
        return true;
      },
      30.0);
  const dtpp::test::RecordedDecisions recs = dtpp::test::readRecordFiles(files);
  std::lock_guard<std::mutex> lock(g_mutex);
  ASSERT_TRUE(observed) << "the observations of step " << steps - 1
                        << " did not arrive (the simulator published them before the planners "
                           "recorded step "
                        << steps << ")";

  // Finished, without digest mismatches.
  std::map<int, nlohmann::json> finals;
  for (const auto& [id, line] : final_lines) finals[id] = nlohmann::json::parse(line);
  for (int id : finishers) {
    EXPECT_EQ(finals[id]["digest_mismatches"].get<int>(), 0) << "planner " << id;
  }

  // Agreement at every step.
  std::map<int, std::vector<int>> view;
  for (int t = 0; t <= steps; ++t) {
    const dtpp::test::RecordedDecision* first = nullptr;
    for (const auto& [key, r] : recs) {
      if (key.first != t) continue;
      if (!first) {
        first = &r;
        view[t] = r.members;
      }
      EXPECT_EQ(r.members, view[t]) << "t=" << t << " robot " << key.second;
      EXPECT_EQ(r.task_digest, first->task_digest) << "t=" << t << " robot " << key.second;
      EXPECT_EQ(r.state_digest, first->state_digest) << "t=" << t << " robot " << key.second;
      EXPECT_TRUE(r.digests_agree) << "t=" << t << " robot " << key.second;
    }
    ASSERT_TRUE(first) << "no planner recorded step " << t;
    EXPECT_FALSE(view[t].empty()) << "t=" << t << ": record without members";
    for (int a : view[t]) {
      if (a == dead && !recs.count({t, a})) continue;  // died at this step after committing
      EXPECT_TRUE(recs.count({t, a})) << "member " << a << " did not record step " << t;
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
    for (const auto& [key, r] : recs)
      if (key.first > left && key.second != dead && r.commitment) ++committed;
    EXPECT_GT(committed, 0) << "nobody took a task after robot " << dead << " left";
  }

  if (expect_fuzz) {
    for (const auto& [id, j] : finals)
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
    EXPECT_EQ(finals.size(), sc.agents.size());
  }

  for (const std::string& counter : dtpp::test::splitList(expect_drops)) {
    for (int id : finishers) {
      std::uint64_t n = 0;
      for (dtpp::TeamChannel c : dtpp::kAllTeamChannels) {
        const auto& ch = finals[id]["channels"][dtpp::teamChannelSuffix(c)];
        ASSERT_TRUE(ch.contains(counter)) << "planner " << id << ": no counter " << counter;
        n += ch[counter].get<std::uint64_t>();
      }
      EXPECT_GT(n, 0u) << "planner " << id << " counted no " << counter
                       << " drop: the attack was not refused by the check it targets";
    }
  }

  if (exact) {
    // Agreement is asserted above on every planner's status, step by step.
    dtpp::test::OfflineCompareOptions compare;
    compare.check_digests = false;
    compare.admission_delay = admission_delay;
    dtpp::test::expectOfflineDecisions(sc, static_cast<std::uint64_t>(seed), steps, recs, compare);
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "fault_checker");
  return RUN_ALL_TESTS();
}
