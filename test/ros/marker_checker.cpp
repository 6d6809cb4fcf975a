// rostest checker of planner_markers.test: two planner nodes and the kinematic simulator run the
// two-turtlebot scenario; every MarkerArray on /dtpp/markers is checked against independent
// truth: each planner's step record file (cell, commitment, action, belief marginals) and the
// offline reference loop (dtpp::ClosedLoop, which the team reproduces exactly: tasks alive at t
// with tf, belief). The markers of step t carry the stamp of the planner's StepRecord of step t,
// which is how a MarkerArray is matched to its step. The received messages are also replayed into
// an rviz-like store (MarkerStore): no two publishers may write the same (ns, id), and after
// each message the store must hold exactly what that publisher shows now (its DELETEs work).
// Parameters: ~scenario, ~seed, ~steps, ~records (comma-separated files), ~timeout (s, times
// DTPP_TEST_TIME_SCALE).

#include <dtpp/StepRecord.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

#include "checker_wait.hpp"
#include "dtpp/core/loop/closed_loop.hpp"
#include "dtpp/core/scenario_models.hpp"
#include "dtpp/core/task_synthesis.hpp"
#include "dtpp/render/grid_scene.hpp"
#include "dtpp/ros/marker_scene.hpp"
#include "dtpp/ros/scene_markers.hpp"
#include "record_check.hpp"

namespace {

using visualization_msgs::Marker;
using Key = std::pair<std::string, int>;

dtpp::test::RecordedDecisions g_records;  // (t, robot), from the ~record files

struct Received {
  std::string publisher;
  visualization_msgs::MarkerArray msg;
};
std::vector<Received> g_markers;                   // in arrival order
std::map<std::pair<int, ros::Time>, int> g_steps;  // (robot, stamp) -> step

void onMarkers(const ros::MessageEvent<const visualization_msgs::MarkerArray>& e) {
  g_markers.push_back({e.getPublisherName(), *e.getConstMessage()});
}
void onStep(const dtpp::StepRecord::ConstPtr& m) {
  g_steps[{m->robot_id, m->header.stamp}] = m->step;
}

// True once every robot's MarkerArray of step `last` (stamped like its StepRecord) arrived.
bool lastMarkersArrived(const dtpp::Scenario& sc, int last) {
  for (const dtpp::AgentSpec& a : sc.agents) {
    std::optional<ros::Time> stamp;
    for (const auto& [key, t] : g_steps)
      if (key.first == a.id && t == last) stamp = key.second;
    if (!stamp) return false;
    bool seen = false;
    for (const Received& rx : g_markers)
      for (const Marker& m : rx.msg.markers)
        seen = seen || (m.ns == "robot_footprints" && m.action == Marker::ADD && m.id == a.id &&
                        m.header.stamp == *stamp);
    if (!seen) return false;
  }
  return true;
}

// The namespaces of the world layer that depend on the belief (docs/render_live.md).
bool isBeliefLayer(const std::string& ns) {
  return ns == "cells" || ns == "obstacles" || ns == "uncertain" || ns == "uncertain_outline" ||
         ns == "belief" || ns == "scene_info";
}

TEST(PlannerMarkers, MatchRecordsAndOfflineLoop) {
  ros::NodeHandle nh, pnh("~");
  // Subscribe first: the planners publish from step 0 on.
  ros::Subscriber markers_sub = nh.subscribe("/dtpp/markers", 10000, onMarkers);
  ros::Subscriber steps_sub = nh.subscribe("/dtpp/steps", 10000, onStep);
  std::string path, records;
  int seed = 1, steps = 10;
  double timeout = 50.0;
  ASSERT_TRUE(pnh.getParam("scenario", path));
  pnh.getParam("seed", seed);
  pnh.getParam("steps", steps);
  pnh.getParam("timeout", timeout);
  ASSERT_TRUE(pnh.getParam("records", records));
  const dtpp::Scenario sc = dtpp::loadScenario(path);
  const int n = static_cast<int>(sc.agents.size());
  const size_t expected = static_cast<size_t>((steps + 1) * n);
  const std::vector<std::string> record_files = dtpp::test::splitList(records);
  // The planners' start handshake (~wait_for_subscribers) holds step 0 until this node listens,
  // so every StepRecord and MarkerArray reaches it; the files are read as they grow.
  const bool complete = dtpp::test::spinUntil(
      [&] {
        g_records = dtpp::test::readRecordFiles(record_files);
        return g_records.size() >= expected && g_steps.size() >= expected &&
               lastMarkersArrived(sc, steps);
      },
      timeout);
  ASSERT_EQ(g_records.size(), expected) << "not every robot recorded every step in time";
  ASSERT_EQ(g_steps.size(), expected) << "not every StepRecord arrived on /dtpp/steps";
  ASSERT_TRUE(complete) << "the MarkerArrays of step " << steps << " did not arrive within "
                        << timeout * dtpp::test::testTimeScale() << " s";
  // The belief checks below need the marginals in every record (~record field "belief").
  for (const auto& [key, r] : g_records)
    ASSERT_EQ(static_cast<int>(r.belief.size()), sc.world.numUncertain())
        << "t=" << key.first << " robot " << key.second << ": record without the belief";

  // Offline truth: the reference loop the team reproduces (step_checker checks the decisions).
  const dtpp::ScenarioModels models(sc);
  dtpp::PolicyLibrary library(models.planning, sc.world, dtpp::synthesisOptions(sc.planner));
  dtpp::ClosedLoopOptions opt;
  opt.seed = static_cast<std::uint64_t>(seed);
  opt.planner = dtpp::plannerOptions(sc.planner);
  dtpp::ClosedLoop loop(sc, models.planning, models.execution, library, opt);
  std::map<int, dtpp::TraceStep> offline;
  loop.run(steps, [&](const dtpp::TraceStep& r) { offline[r.t] = r; });
  ASSERT_EQ(offline.size(), static_cast<size_t>(steps + 1));

  const double cs = sc.cell_size;
  const int nu = sc.world.numUncertain();
  dtpp::MarkerStore store;                           // what rviz would show
  std::map<Key, std::string> writer;                 // (ns, id) -> the publisher that sent it
  std::map<std::string, std::set<Key>> latest_adds;  // publisher -> its last message's ADDs
  std::map<std::string, int> robot_of;               // planner publisher -> its robot
  std::set<std::string> belief_publishers;
  std::map<int, std::set<int>> steps_seen;  // robot -> steps with markers
  int deletes = 0, belief_checks = 0, world_steps = 0, moved = 0, committed = 0;

  for (const Received& rx : g_markers) {
    const auto& ms = rx.msg.markers;
    std::set<Key> adds;
    for (const Marker& m : ms) {
      const Key key{m.ns, m.id};
      EXPECT_EQ(m.header.frame_id, "map") << rx.publisher << " " << m.ns;
      if (m.action == Marker::DELETE) {
        ++deletes;
        EXPECT_EQ(writer.count(key) ? writer[key] : rx.publisher, rx.publisher)
            << rx.publisher << " deletes " << m.ns << "/" << m.id << " of another publisher";
        store.erase(m.ns, m.id);
      } else {
        ASSERT_EQ(m.action, Marker::ADD) << rx.publisher << " " << m.ns << " (no DELETEALL)";
        auto w = writer.emplace(key, rx.publisher).first;
        EXPECT_EQ(w->second, rx.publisher)
            << m.ns << "/" << m.id << " is written by two publishers";
        const auto sm = dtpp::fromMarkerMsg(m);
        ASSERT_TRUE(sm) << m.ns;
        store.add(*sm, ros::Time());
        adds.insert(key);
      }
      if (isBeliefLayer(m.ns)) belief_publishers.insert(rx.publisher);
    }
    latest_adds[rx.publisher] = adds;
    // The store holds exactly each publisher's latest picture: updates and DELETEs of one never
    // touch another's markers, and vanished markers of this one are gone.
    std::set<Key> in_store_of_publisher;
    for (const dtpp::SceneMarker& m : store.markers())
      if (writer.at({m.ns, m.id}) == rx.publisher) in_store_of_publisher.insert({m.ns, m.id});
    EXPECT_EQ(in_store_of_publisher, adds) << rx.publisher;

    // Planner messages carry exactly one robot footprint: their robot.
    std::vector<const Marker*> footprints;
    for (const Marker& m : ms)
      if (m.ns == "robot_footprints" && m.action == Marker::ADD) footprints.push_back(&m);
    if (footprints.empty()) {
      // The simulator's truth layer (or another non-planner publisher): no planner content.
      for (const Marker& m : ms)
        EXPECT_EQ(dtpp::layerOfNamespace(m.ns), dtpp::SceneLayer::kWorld)
            << rx.publisher << " " << m.ns;
      continue;
    }
    ASSERT_EQ(footprints.size(), 1u) << rx.publisher << " shows more than its own robot";
    const int robot = footprints[0]->id;
    auto known = robot_of.emplace(rx.publisher, robot).first;
    EXPECT_EQ(known->second, robot) << rx.publisher << " changed robots";

    // Step of this message: the stamp of the planner's StepRecord.
    const ros::Time stamp = footprints[0]->header.stamp;
    for (const Marker& m : ms) EXPECT_EQ(m.header.stamp, stamp) << rx.publisher << " " << m.ns;
    const auto step_it = g_steps.find({robot, stamp});
    ASSERT_NE(step_it, g_steps.end()) << rx.publisher << ": no StepRecord with the markers' stamp";
    const int t = step_it->second;
    EXPECT_TRUE(steps_seen[robot].insert(t).second) << "robot " << robot << " t=" << t << " twice";
    const dtpp::test::RecordedDecision& rec = g_records.at({t, robot});
    const dtpp::TraceStep& off = offline.at(t);
    const std::string where = "robot " + std::to_string(robot) + " t=" + std::to_string(t);

    std::map<Key, const Marker*> by_key;
    for (const Marker& m : ms)
      if (m.action == Marker::ADD) by_key[{m.ns, m.id}] = &m;
    auto find = [&](const std::string& ns, int id) -> const Marker* {
      auto it = by_key.find({ns, id});
      return it == by_key.end() ? nullptr : it->second;
    };

    // Robot layer: the footprint at the recorded cell's centre.
    EXPECT_NEAR(footprints[0]->pose.position.x, (rec.cell.x + 0.5) * cs, 1e-9) << where;
    EXPECT_NEAR(footprints[0]->pose.position.y, (rec.cell.y + 0.5) * cs, 1e-9) << where;
    for (const Marker& m : ms) {
      if (dtpp::layerOfNamespace(m.ns) != dtpp::SceneLayer::kRobots || m.action != Marker::ADD)
        continue;
      if (m.ns.rfind("robot_", 0) == 0 && m.ns != "robot_footprints" && m.ns != "robot_ids")
        EXPECT_EQ(m.ns, "robot_" + std::to_string(robot)) << where;
      else
        EXPECT_EQ(m.id, robot) << where << " " << m.ns;
    }
    // The commitment line exactly when the record has a commitment; it ends on that task's goal.
    const Marker* line = find("commitments", robot);
    EXPECT_EQ(line != nullptr, rec.commitment.has_value()) << where;
    if (line && rec.commitment) {
      ++committed;
      ASSERT_EQ(line->points.size(), 2u);
      bool on_goal = false;
      for (const dtpp::TraceTask& k : off.tasks)
        if (k.task.id == *rec.commitment)
          for (const dtpp::Cell& g : k.task.goal)
            on_goal = on_goal || (std::abs(line->points[1].x - (g.x + 0.5) * cs) < 1e-9 &&
                                  std::abs(line->points[1].y - (g.y + 0.5) * cs) < 1e-9);
      EXPECT_TRUE(on_goal) << where << ": commitment line does not end on task " << *rec.commitment;
    }
    // The planned next cell is the target of the recorded action.
    const dtpp::ActionId action = dtpp::parseGridAction(rec.action);
    ASSERT_GE(action, 0) << rec.action;
    const dtpp::Cell target = dtpp::actionTarget(rec.cell, action);
    const bool moves = target != rec.cell && sc.world.inside(target);
    const Marker* next = find("next_cells", robot);
    EXPECT_EQ(next != nullptr, moves) << where << " action " << rec.action;
    if (next && moves) {
      ++moved;
      double cx = 0, cy = 0;
      for (size_t k = 0; k + 1 < next->points.size(); ++k) {
        cx += next->points[k].x;
        cy += next->points[k].y;
      }
      const double np = static_cast<double>(next->points.size() - 1);
      EXPECT_NEAR(cx / np, (target.x + 0.5) * cs, 1e-9) << where;
      EXPECT_NEAR(cy / np, (target.y + 0.5) * cs, 1e-9) << where;
    }

    // Task layer, in this planner's namespaces: exactly the tasks alive at t, text = tf - t.
    const std::string suffix = "/robot_" + std::to_string(robot);
    std::map<int, std::string> time_left;
    for (const Marker& m : ms) {
      if (m.action != Marker::ADD || dtpp::layerOfNamespace(m.ns) != dtpp::SceneLayer::kTasks)
        continue;
      const bool own = m.ns.size() > suffix.size() &&
                       m.ns.compare(m.ns.size() - suffix.size(), suffix.size(), suffix) == 0;
      EXPECT_TRUE(own) << where << ": task namespace " << m.ns << " is not per robot";
      if ((own ? m.ns.substr(0, m.ns.size() - suffix.size()) : m.ns) == "goal_time_left")
        time_left[m.id] = m.text;
    }
    std::map<int, std::string> expected_left;
    for (const dtpp::TraceTask& k : off.tasks)
      expected_left[k.task.id] = std::to_string(k.task.tf - t);
    EXPECT_EQ(time_left, expected_left) << where;

    // World layer: alpha of every uncertain block = the belief marginal in the record (and in
    // every other planner's record, and offline); the title names the step.
    const bool world = find("uncertain_outline", 0) != nullptr;
    if (!world) continue;
    ++world_steps;
    const Marker* title = find(dtpp::kSceneInfoNs, 0);
    ASSERT_TRUE(title) << where;
    EXPECT_EQ(title->text, "t = " + std::to_string(t)) << where;
    ASSERT_EQ(static_cast<int>(rec.belief.size()), nu) << where;
    ASSERT_EQ(static_cast<int>(off.belief.size()), nu) << where;
    for (int i = 0; i < nu; ++i) {
      EXPECT_NEAR(rec.belief[i], off.belief[i], 1e-12) << where << " cell " << i;
      for (const auto& [key, other] : g_records)
        if (key.first == t) {
          EXPECT_EQ(other.belief[i], rec.belief[i]) << where << " cell " << i;
        }
      const Marker* block = find("uncertain", i);
      if (rec.belief[i] > 0.004) {
        ASSERT_TRUE(block) << where << " cell " << i;
        EXPECT_NEAR(block->color.a, rec.belief[i], 1e-6) << where << " cell " << i;
        const dtpp::Cell c = sc.world.uncertainCell(i);
        EXPECT_NEAR(block->pose.position.x, (c.x + 0.5) * cs, 1e-9) << where;
        EXPECT_NEAR(block->pose.position.y, (c.y + 0.5) * cs, 1e-9) << where;
        ++belief_checks;
      } else {
        EXPECT_EQ(block, nullptr) << where << " cell " << i << " (P(blocked) ~ 0)";
      }
    }
  }

  std::printf(
      "marker_checker: %zu MarkerArrays, %d DELETEs, %d moves, %d commitments, %d belief "
      "blocks checked, %d world-layer steps\n",
      g_markers.size(), deletes, moved, committed, belief_checks, world_steps);
  // Every planner showed every step; the belief layer came from exactly one planner, the
  // lowest-id one (the ~world_markers default).
  ASSERT_EQ(static_cast<int>(robot_of.size()), n) << "markers of every planner";
  for (const dtpp::AgentSpec& a : sc.agents)
    EXPECT_EQ(steps_seen[a.id].size(), static_cast<size_t>(steps + 1)) << "robot " << a.id;
  ASSERT_EQ(belief_publishers.size(), 1u);
  const auto owner = robot_of.find(*belief_publishers.begin());
  ASSERT_NE(owner, robot_of.end()) << *belief_publishers.begin() << " is not a planner";
  int lowest = sc.agents.front().id;
  for (const dtpp::AgentSpec& a : sc.agents) lowest = std::min(lowest, a.id);
  EXPECT_EQ(owner->second, lowest);
  EXPECT_EQ(world_steps, steps + 1);
  // The run must exercise what is checked: moves, commitments, vanished tasks (DELETEs), a
  // belief away from zero.
  EXPECT_GT(moved, 0);
  EXPECT_GT(committed, 0);
  EXPECT_GT(deletes, 0);
  EXPECT_GT(belief_checks, 0);
  // The final picture (what rviz shows at the end): one footprint per robot at its last cell.
  std::map<int, dtpp::Cell> final_cells;
  for (const dtpp::SceneMarker& m : store.markers())
    if (m.ns == "robot_footprints")
      final_cells[m.id] = {static_cast<int>(std::floor(m.position.x() / cs)),
                           static_cast<int>(std::floor(m.position.y() / cs))};
  ASSERT_EQ(static_cast<int>(final_cells.size()), n);
  for (const auto& [id, cell] : final_cells) EXPECT_EQ(cell, g_records.at({steps, id}).cell);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "marker_checker");
  return RUN_ALL_TESTS();
}
