// Traces of tasks whose goal is uncertain (issue 17): dtpp_run's trace records the belief that
// each goal candidate is a real goal, and the rendered frame draws every candidate with opacity =
// that belief. Truth: the shipped scenario's robot sees a shelf only from the shelf itself
// (accuracy 1 there, 0.5 = no information beyond) and the shelves' priors are independent, so the
// belief of a shelf is its prior until the robot stands on it, then exactly its truth.

#include <gtest/gtest.h>

#include <sstream>

#include "dtpp/core/loop/closed_loop.hpp"
#include "dtpp/core/loop/trace_io.hpp"
#include "dtpp/core/loop/trace_reader.hpp"
#include "dtpp/core/scenario_models.hpp"
#include "dtpp/core/task_synthesis.hpp"
#include "dtpp/render/trace_scene.hpp"

namespace dtpp {
namespace {

// dtpp_run's trace of the shipped scenario, as JSON Lines.
std::string shippedTrace(const Scenario& sc, int steps) {
  const ScenarioModels models(sc);
  PolicyLibrary library(models.planning, sc.world, synthesisOptions(sc.planner));
  ClosedLoopOptions opt;
  opt.seed = 1;
  opt.planner = plannerOptions(sc.planner);
  ClosedLoop loop(sc, models.planning, models.execution, library, opt);
  std::ostringstream out;
  loop.run(steps, [&](const TraceStep& s) { out << traceStepToJson(s).dump() << "\n"; });
  return out.str();
}

double opacityOf(const GridSceneState& st, Cell c) {
  for (const TaskView& t : st.tasks)
    for (size_t g = 0; g < t.goal.size(); ++g)
      if (t.goal[g] == c) return g < t.goal_belief.size() ? t.goal_belief[g] : 1.0;
  ADD_FAILURE() << "cell [" << c.x << ", " << c.y << "] is not drawn as a goal";
  return -1.0;
}

TEST(TraceGoalCandidates, EveryFrameDrawsTheCandidatesAtTheirBelief) {
  const Scenario sc = loadScenario(DTPP_SOURCE_DIR "/scenarios/uncertain_goals.yaml");
  ASSERT_EQ(sc.world.numGoalCandidates(), 2);
  const Trace tr = parseTrace(shippedTrace(sc, 20), "uncertain_goals.jsonl");
  const Cell near{2, 2}, far{6, 6};
  bool saw_near = false, saw_far = false;
  for (size_t i = 0; i < tr.records.size(); ++i) {
    const TraceRecord& rec = tr.records[i];
    ASSERT_EQ(rec.goal_belief.size(), 2u) << "t=" << rec.t;
    ASSERT_EQ(rec.true_goal, (std::vector<bool>{false, true}));
    ASSERT_EQ(rec.tasks.size(), 1u);
    EXPECT_EQ(rec.tasks[0].goal_candidates, (std::vector<int>{0, 1}));
    const GridSceneState st = sceneStateFromTrace(sc, tr, i);
    saw_near = saw_near || rec.robots[0].cell == near;
    saw_far = saw_far || rec.robots[0].cell == far;
    EXPECT_NEAR(opacityOf(st, near), saw_near ? 0.0 : 0.5, 1e-12) << "t=" << rec.t;
    EXPECT_NEAR(opacityOf(st, far), saw_far ? 1.0 : 0.5, 1e-12) << "t=" << rec.t;
  }
  EXPECT_TRUE(saw_near) << "the robot checks the near shelf first (README)";
  EXPECT_TRUE(saw_far) << "and then reaches the far one";
}

TEST(TraceGoalCandidates, OldTracesWithoutGoalBeliefStillRender) {
  const Scenario sc = loadScenario(DTPP_SOURCE_DIR "/scenarios/uncertain_goals.yaml");
  // A line written before issue 17's trace fields: no goal_belief, no goal_candidates.
  const Trace tr =
      parseTrace(R"({"t": 0, "robots": [{"id": 1, "cell": [0, 0]}], "belief": [0.5, 0.5],)"
                 R"( "tasks": [{"id": 1, "goal": [[0, 6]], "tf": 30}]})",
                 "old.jsonl");
  const GridSceneState st = sceneStateFromTrace(sc, tr, 0);
  ASSERT_EQ(st.tasks.size(), 1u);
  EXPECT_EQ(st.tasks[0].goal, (std::vector<Cell>{{0, 6}}));
  // A candidate index the scenario does not have is an error naming the field.
  const Trace bad =
      parseTrace(R"({"t": 0, "robots": [{"id": 1, "cell": [0, 0]}], "belief": [0.5, 0.5],)"
                 R"( "tasks": [{"id": 1, "goal": [], "goal_candidates": [2], "tf": 30}]})",
                 "bad.jsonl");
  try {
    sceneStateFromTrace(sc, bad, 0);
    ADD_FAILURE() << "accepted goal candidate 2";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("goal_candidates[0]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dtpp
