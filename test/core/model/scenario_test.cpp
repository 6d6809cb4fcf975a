#include "dtpp/core/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

const char* kValid = R"(
name: small
cell_size: 0.5
grid:
  - "..u"
  - ".#U"
  - "..."
uncertain:
  - {cell: [2, 2], prior: 0.3}
model: {move_failure_probability: 0.2, accuracy_by_distance: [1, 0.9], flip_probability: 0}
planner: {lookahead: 2}
agents:
  - {id: 4, start: [0, 0], kind: turtlebot}
  - {id: 2, start: [1, 2]}
tasks:
  - {id: 9, goal: [[2, 0]], t0: 1, tf: 6, reward: [0, 10, 18], candidates: [4]}
  - {id: 3, goal: [[0, 1], [0, 2]], tf: 5, reward: [0, 5]}
task_generator: {tasks_alive: 2, horizon: [5, 9], reward: [0, 10, 18], seed: 7}
)";

TEST(Scenario, ParsesEveryField) {
  const Scenario s = parseScenario(kValid, "valid.yaml");
  EXPECT_EQ(s.name, "small");
  EXPECT_DOUBLE_EQ(s.cell_size, 0.5);
  EXPECT_EQ(s.world.kind({1, 1}), CellKind::kObstacle);
  ASSERT_EQ(s.world.numUncertain(), 2);
  // Uncertain cells in order of increasing y: [2, 1] (U, truly blocked) then [2, 2] (u).
  EXPECT_EQ(s.world.uncertainCell(0), (Cell{2, 1}));
  EXPECT_TRUE(s.world.trulyBlocked(0));
  EXPECT_DOUBLE_EQ(s.world.priorBlocked(0), 0.5);
  EXPECT_EQ(s.world.uncertainCell(1), (Cell{2, 2}));
  EXPECT_FALSE(s.world.trulyBlocked(1));
  EXPECT_DOUBLE_EQ(s.world.priorBlocked(1), 0.3);
  EXPECT_DOUBLE_EQ(s.model.move_failure_probability, 0.2);
  EXPECT_DOUBLE_EQ(s.model.accuracy(1), 0.9);
  EXPECT_DOUBLE_EQ(s.model.accuracy(2), 0.5);
  EXPECT_EQ(s.planner.lookahead, 2);
  ASSERT_EQ(s.agents.size(), 2u);
  EXPECT_EQ(s.agents[0].id, 2);  // sorted by id
  EXPECT_EQ(s.agents[1].kind, "turtlebot");
  ASSERT_EQ(s.tasks.size(), 2u);
  EXPECT_EQ(s.tasks[0].id, 3);
  EXPECT_EQ(s.tasks[0].t0, 0);
  EXPECT_TRUE(s.tasks[0].isCandidate(4));
  EXPECT_FALSE(s.tasks[1].isCandidate(2));
  EXPECT_EQ(s.tasks[1].horizon(), 5);
  ASSERT_TRUE(s.task_generator.has_value());
  EXPECT_EQ(s.task_generator->horizon_max, 9);
  EXPECT_EQ(s.task_generator->seed, 7u);
}

// Each bad input must name the field and the value.
struct BadCase {
  const char* from;
  const char* to;
  const char* field;
  const char* value;
};

TEST(Scenario, ErrorsNameFileFieldAndValue) {
  const BadCase cases[] = {
      {"tf: 6", "tf: 1", "tasks[0].tf", "1"},
      {"cell_size: 0.5", "cell_size: -1", "cell_size", "-1"},
      {"\"..u\"", "\"..x\"", "grid[0]", "..x"},
      {"\".#U\"", "\".#U.\"", "grid[1]", ".#U."},
      {"prior: 0.3", "prior: 1.3", "uncertain[0].prior", "1.3"},
      {"{cell: [2, 2]", "{cell: [0, 0]", "uncertain[0].cell", "[0, 0]"},
      {"start: [0, 0]", "start: [1, 1]", "agents[0].start", "[1, 1]"},
      {"start: [0, 0]", "start: [9, 0]", "agents[0].start", "[9, 0]"},
      {"start: [0, 0]", "start: [1, 2]", "agents[1].start", "[1, 2]"},
      {"kind: turtlebot", "kind: drone", "agents[0].kind", "drone"},
      {"candidates: [4]", "candidates: [5]", "tasks[0].candidates[0]", "5"},
      {"goal: [[2, 0]]", "goal: [[1, 1]]", "tasks[0].goal[0]", "[1, 1]"},
      {"reward: [0, 5]", "reward: []", "tasks[1].reward", "[]"},
      {"horizon: [5, 9]", "horizon: [9, 5]", "task_generator.horizon", "[9, 5]"},
      {"lookahead: 2", "lookahed: 2", "planner.lookahed", ""},
      {"flip_probability: 0", "flip_probability: x", "model.flip_probability", "x"},
      {"id: 2,", "id: 4,", "agents[1].id", "4"},
  };
  for (const BadCase& c : cases) {
    std::string text = kValid;
    const size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, std::string(c.from).size(), c.to);
    try {
      parseScenario(text, "bad.yaml");
      ADD_FAILURE() << "no error for " << c.to;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "bad.yaml");
      EXPECT_EQ(e.field(), c.field) << e.what();
      EXPECT_EQ(e.value(), c.value) << e.what();
    }
  }
}

TEST(Scenario, MissingFileAndBrokenYaml) {
  EXPECT_THROW(loadScenario("/nonexistent/scenario.yaml"), InputError);
  EXPECT_THROW(parseScenario("grid: [", "broken.yaml"), InputError);
  EXPECT_THROW(parseScenario("agents: []", "nogrid.yaml"), InputError);
}

TEST(Scenario, EveryShippedScenarioLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(DTPP_SOURCE_DIR "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(loadScenario(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 1);
}

}  // namespace
}  // namespace dtpp
