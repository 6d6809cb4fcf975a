#include "dtpp/core/scenario.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <set>

#include "dtpp/core/input_limits.hpp"
#include "scenario_map.hpp"
#include "yaml_reader.hpp"

namespace dtpp {

using detail::YamlReader;

const AgentSpec* Scenario::agent(AgentId id) const {
  for (const auto& a : agents)
    if (a.id == id) return &a;
  return nullptr;
}

const TaskSpec* Scenario::task(TaskId id) const {
  for (const auto& t : tasks)
    if (t.id == id) return &t;
  return nullptr;
}

namespace {

std::string cellText(const Cell& c) {
  return "[" + std::to_string(c.x) + ", " + std::to_string(c.y) + "]";
}

void requireProbability(const YamlReader& r, double v) {
  if (v < 0.0 || v > 1.0) r.fail("must be a probability in [0, 1]");
}

// Size checks before anything is allocated (README, "Limits and exit codes").
void checkGridSize(const YamlReader& grid, std::int64_t width, std::int64_t height) {
  if (width < 1) grid.item(0).fail("the first row is empty");
  if (width * height > limits::kGridCells)
    grid.fail("a " + std::to_string(width) + "x" + std::to_string(height) +
              " grid is larger than the limit of " + std::to_string(limits::kGridCells) + " cells");
}

void checkTaskTimes(const YamlReader& t, const TaskSpec& task) {
  if (task.id == std::numeric_limits<std::int32_t>::min())
    t.child("id").fail("reserved: the team wire's 'no task' value");
  if (task.tf > limits::kTime)
    t.child("tf").fail("must be <= " + std::to_string(limits::kTime) + " (steps)");
  if (task.tf - task.t0 > limits::kTaskHorizon)
    t.child("tf").fail("tf - t0 = " + std::to_string(task.tf - task.t0) +
                       " is longer than the limit of " + std::to_string(limits::kTaskHorizon) +
                       " steps");
}

void checkRewardLength(const YamlReader& r) {
  if (r.node().IsSequence() && r.size() > static_cast<size_t>(limits::kRewardLength))
    r.fail("more than the limit of " + std::to_string(limits::kRewardLength) + " entries");
}

// Grid rows are written top row first; y counts from the bottom.
GridWorld parseGrid(const YamlReader& scenario) {
  const YamlReader grid = scenario.child("grid");
  grid.expectSequence();
  if (grid.size() == 0) grid.fail("the grid needs at least one row");
  const int height = static_cast<int>(grid.size());
  const std::int64_t row_length = static_cast<std::int64_t>(grid.item(0).asString().size());
  checkGridSize(grid, row_length, height);
  const int width = static_cast<int>(row_length);
  std::vector<CellKind> kinds(static_cast<size_t>(width) * height);
  std::vector<bool> blocked(kinds.size(), false);
  std::vector<double> prior(kinds.size(), 0.5);
  for (int r = 0; r < height; ++r) {
    const YamlReader row = grid.item(r);
    const std::string text = row.asString();
    if (static_cast<int>(text.size()) != width)
      row.fail("every row must have " + std::to_string(width) + " characters like the first");
    const int y = height - 1 - r;
    for (int x = 0; x < width; ++x) {
      const size_t i = static_cast<size_t>(y) * width + x;
      switch (text[x]) {
        case '.':
          kinds[i] = CellKind::kFree;
          break;
        case '#':
          kinds[i] = CellKind::kObstacle;
          break;
        case 'u':
          kinds[i] = CellKind::kUncertain;
          break;
        case 'U':
          kinds[i] = CellKind::kUncertain;
          blocked[i] = true;
          break;
        default:
          row.fail(std::string("unknown cell character '") + text[x] + "' (use . # u U)");
      }
    }
  }
  if (scenario.has("uncertain")) {
    const YamlReader list = scenario.child("uncertain");
    list.expectSequence();
    for (size_t k = 0; k < list.size(); ++k) {
      const YamlReader u = list.item(k);
      u.expectMap({"cell", "prior"});
      const YamlReader cell_r = u.child("cell");
      const Cell c = cell_r.asCell();
      if (c.x < 0 || c.y < 0 || c.x >= width || c.y >= height ||
          kinds[static_cast<size_t>(c.y) * width + c.x] != CellKind::kUncertain)
        cell_r.fail("is not an uncertain cell (u or U) of the grid");
      const YamlReader p = u.child("prior");
      const double v = p.asDouble();
      requireProbability(p, v);
      prior[static_cast<size_t>(c.y) * width + c.x] = v;
    }
  }
  return GridWorld(width, height, std::move(kinds), std::move(blocked), std::move(prior));
}

GridModelParams parseModel(const YamlReader& scenario) {
  GridModelParams p;
  if (!scenario.has("model")) return p;
  const YamlReader m = scenario.child("model");
  m.expectMap({"move_failure_probability", "accuracy_by_distance", "accuracy_beyond",
               "flip_probability", "flip_guard_distance", "move_cost", "max_uncertain_cells",
               "goal_accuracy_by_distance", "goal_accuracy_beyond"});
  auto prob = [&](const char* key, double& out) {
    if (!m.has(key)) return;
    const YamlReader r = m.child(key);
    out = r.asDouble();
    requireProbability(r, out);
  };
  prob("move_failure_probability", p.move_failure_probability);
  if (p.move_failure_probability >= 1.0)
    m.child("move_failure_probability").fail("must be below 1 (robots must be able to move)");
  prob("accuracy_beyond", p.accuracy_beyond);
  prob("flip_probability", p.flip_probability);
  prob("goal_accuracy_beyond", p.goal_accuracy_beyond);
  auto accuracies = [&](const char* key, std::vector<double>& out) {
    if (!m.has(key)) return;
    const YamlReader r = m.child(key);
    out = r.asDoubles();
    for (size_t i = 0; i < out.size(); ++i) requireProbability(r.item(i), out[i]);
  };
  accuracies("accuracy_by_distance", p.accuracy_by_distance);
  accuracies("goal_accuracy_by_distance", p.goal_accuracy_by_distance);
  p.flip_guard_distance = m.getInt("flip_guard_distance", p.flip_guard_distance);
  if (p.flip_guard_distance < 0) m.child("flip_guard_distance").fail("must be >= 0");
  p.move_cost = m.getDouble("move_cost", p.move_cost);
  if (p.move_cost < 0.0) m.child("move_cost").fail("must be >= 0");
  p.max_uncertain_cells = m.getInt("max_uncertain_cells", p.max_uncertain_cells);
  if (p.max_uncertain_cells < 0 || p.max_uncertain_cells > 12)
    m.child("max_uncertain_cells").fail("must be in [0, 12]");
  return p;
}

SecondaryObjective parseSecondary(const YamlReader& r) {
  const std::string v = r.asString();
  if (v == "moves") return SecondaryObjective::kMoves;
  if (v == "time") return SecondaryObjective::kTime;
  r.fail("must be 'moves' or 'time'");
}

bool parseBool(const YamlReader& r) {
  const std::string v = r.asString();
  if (v == "true") return true;
  if (v == "false") return false;
  r.fail("must be true or false");
}

PlannerParams parsePlanner(const YamlReader& scenario) {
  PlannerParams p;
  if (!scenario.has("planner")) return p;
  const YamlReader r = scenario.child("planner");
  r.expectMap({"lookahead", "max_iterations", "damping", "candidate_threshold", "max_candidates",
               "max_belief_points", "secondary"});
  if (r.has("secondary")) p.secondary = parseSecondary(r.child("secondary"));
  auto positive = [&](const char* key, int& out, int lo, int hi) {
    out = r.getInt(key, out);
    if (out < lo || out > hi)
      r.child(key).fail("must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  positive("lookahead", p.lookahead, 1, 6);
  positive("max_iterations", p.max_iterations, 1, 100000);
  positive("max_candidates", p.max_candidates, 1, 20);
  positive("max_belief_points", p.max_belief_points, 1, 4096);
  p.damping = r.getDouble("damping", p.damping);
  if (p.damping < 0.0 || p.damping >= 1.0) r.child("damping").fail("must be in [0, 1)");
  p.candidate_threshold = r.getDouble("candidate_threshold", p.candidate_threshold);
  if (p.candidate_threshold < 0.0 || p.candidate_threshold >= 1.0)
    r.child("candidate_threshold").fail("must be in [0, 1)");
  return p;
}

Cell parseFreeCell(const YamlReader& r, const GridWorld& w, bool allow_uncertain) {
  const Cell c = r.asCell();
  if (!w.inside(c))
    r.fail("cell is outside the " + std::to_string(w.width()) + "x" + std::to_string(w.height()) +
           " grid");
  if (w.kind(c) == CellKind::kObstacle) r.fail("cell is a known obstacle");
  if (!allow_uncertain && w.kind(c) == CellKind::kUncertain) r.fail("cell is an uncertain cell");
  return c;
}

std::vector<AgentSpec> parseAgents(const YamlReader& scenario, const GridWorld& w) {
  const YamlReader list = scenario.child("agents");
  list.expectSequence();
  if (list.size() == 0) list.fail("at least one agent is needed");
  std::vector<AgentSpec> agents;
  std::set<AgentId> ids;
  std::set<Cell> starts;
  for (size_t i = 0; i < list.size(); ++i) {
    const YamlReader a = list.item(i);
    a.expectMap({"id", "start", "kind"});
    AgentSpec spec;
    spec.id = a.child("id").asInt();
    if (!ids.insert(spec.id).second) a.child("id").fail("duplicate agent id");
    spec.start = parseFreeCell(a.child("start"), w, false);
    if (!starts.insert(spec.start).second) a.child("start").fail("two agents start in this cell");
    spec.kind = a.getString("kind", spec.kind);
    if (spec.kind != "segway" && spec.kind != "turtlebot")
      a.child("kind").fail("must be 'segway' or 'turtlebot'");
    agents.push_back(spec);
  }
  std::sort(agents.begin(), agents.end(), [](auto& x, auto& y) { return x.id < y.id; });
  return agents;
}

std::vector<AgentId> parseCandidates(const YamlReader& r, const std::vector<AgentSpec>& agents) {
  std::vector<AgentId> out;
  r.expectSequence();
  for (size_t i = 0; i < r.size(); ++i) {
    const AgentId id = r.item(i).asInt();
    if (std::none_of(agents.begin(), agents.end(), [&](const AgentSpec& a) { return a.id == id; }))
      r.item(i).fail("no agent has this id");
    if (std::find(out.begin(), out.end(), id) != out.end()) r.item(i).fail("duplicate candidate");
    out.push_back(id);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<double> parseReward(const YamlReader& r) {
  checkRewardLength(r);
  const std::vector<double> reward = r.asDoubles();
  if (reward.empty()) r.fail("the reward vector needs at least r_0");
  return reward;
}

// A goal entry is a cell [x, y] (a certain goal) or {cell, prior, truth} (an uncertain goal
// candidate, appended to `candidates`, the scenario's environment components after the cells).
void parseGoal(const YamlReader& goal, const GridWorld& w, TaskSpec& task,
               std::vector<GoalCandidate>& candidates) {
  goal.expectSequence();
  if (goal.size() == 0) goal.fail("the goal set needs at least one cell");
  std::vector<Cell> seen;
  for (size_t g = 0; g < goal.size(); ++g) {
    const YamlReader item = goal.item(g);
    if (!item.node().IsMap()) {
      const Cell c = parseFreeCell(item, w, true);
      if (std::find(seen.begin(), seen.end(), c) != seen.end())
        item.fail("duplicate goal cell " + cellText(c));
      seen.push_back(c);
      task.goal.push_back(c);
      continue;
    }
    item.expectMap({"cell", "prior", "truth"});
    GoalCandidate cand;
    cand.cell = parseFreeCell(item.child("cell"), w, false);
    if (std::find(seen.begin(), seen.end(), cand.cell) != seen.end())
      item.child("cell").fail("duplicate goal cell " + cellText(cand.cell));
    seen.push_back(cand.cell);
    const YamlReader prior = item.child("prior");
    cand.prior = prior.asDouble();
    requireProbability(prior, cand.prior);
    cand.truth = parseBool(item.child("truth"));
    if (candidates.size() >= 30) item.fail("more than 30 goal candidates in the scenario");
    task.goal_candidates.push_back(static_cast<int>(candidates.size()));
    candidates.push_back(cand);
  }
}

std::vector<TaskSpec> parseTasks(const YamlReader& scenario, GridWorld& w,
                                 const std::vector<AgentSpec>& agents,
                                 SecondaryObjective default_secondary) {
  std::vector<TaskSpec> tasks;
  if (!scenario.has("tasks")) return tasks;
  const YamlReader list = scenario.child("tasks");
  list.expectSequence();
  std::set<TaskId> ids;
  std::vector<GoalCandidate> candidates;
  for (size_t i = 0; i < list.size(); ++i) {
    const YamlReader t = list.item(i);
    t.expectMap({"id", "goal", "t0", "tf", "reward", "candidates", "secondary"});
    TaskSpec task;
    task.secondary = t.has("secondary") ? parseSecondary(t.child("secondary")) : default_secondary;
    task.id = t.child("id").asInt();
    if (!ids.insert(task.id).second) t.child("id").fail("duplicate task id");
    parseGoal(t.child("goal"), w, task, candidates);
    task.t0 = t.getInt("t0", 0);
    if (task.t0 < 0) t.child("t0").fail("must be >= 0");
    task.tf = t.child("tf").asInt();
    if (task.tf <= task.t0)
      t.child("tf").fail("must be greater than t0 (" + std::to_string(task.t0) + ")");
    checkTaskTimes(t, task);
    task.reward = parseReward(t.child("reward"));
    if (t.has("candidates")) task.candidates = parseCandidates(t.child("candidates"), agents);
    tasks.push_back(task);
  }
  std::sort(tasks.begin(), tasks.end(), [](auto& x, auto& y) { return x.id < y.id; });
  w.setGoalCandidates(std::move(candidates));
  return tasks;
}

TaskGeneratorSpec parseGenerator(const YamlReader& g, const std::vector<AgentSpec>& agents) {
  g.expectMap({"tasks_alive", "horizon", "reward", "candidates", "seed", "goal_size"});
  TaskGeneratorSpec spec;
  spec.tasks_alive = g.getInt("tasks_alive", spec.tasks_alive);
  if (spec.tasks_alive < 1 || spec.tasks_alive > 64)
    g.child("tasks_alive").fail("must be in [1, 64]");
  if (g.has("horizon")) {
    const YamlReader h = g.child("horizon");
    const std::vector<int> range = h.asInts();
    if (range.size() != 2 || range[0] < 1 || range[1] < range[0])
      h.fail("must be [min, max] with 1 <= min <= max");
    if (range[1] > limits::kTaskHorizon)
      h.fail("max is longer than the limit of " + std::to_string(limits::kTaskHorizon) + " steps");
    spec.horizon_min = range[0];
    spec.horizon_max = range[1];
  }
  if (g.has("reward")) spec.reward = parseReward(g.child("reward"));
  if (g.has("candidates")) spec.candidates = parseCandidates(g.child("candidates"), agents);
  if (g.has("seed")) {
    const int seed = g.child("seed").asInt();
    if (seed < 0) g.child("seed").fail("must be >= 0");
    spec.seed = static_cast<std::uint64_t>(seed);
  }
  spec.goal_size = g.getInt("goal_size", spec.goal_size);
  if (spec.goal_size < 1 || spec.goal_size > 9) g.child("goal_size").fail("must be in [1, 9]");
  return spec;
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, "(document)", "", std::string("not valid YAML: ") + e.what());
  }
  const YamlReader r(root, source_name, "");
  r.expectMap({"name", "description", "cell_size", "grid", "map", "uncertain", "model", "planner",
               "agents", "tasks", "task_generator"});
  Scenario s;
  s.source_file = source_name;
  s.name = r.getString("name", source_name);
  s.cell_size = r.getDouble("cell_size", 1.0);
  if (s.cell_size <= 0.0) r.child("cell_size").fail("must be > 0 (metres)");
  s.world =
      r.has("map") ? detail::parseMapWorld(r, source_name, s.cell_size, s.frame) : parseGrid(r);
  s.frame.resolution = s.cell_size;
  s.model = parseModel(r);
  if (s.world.numUncertain() > s.model.max_uncertain_cells)
    r.child(r.has("map") ? "uncertain" : "grid")
        .fail("has " + std::to_string(s.world.numUncertain()) +
              " uncertain cells; model.max_uncertain_cells is " +
              std::to_string(s.model.max_uncertain_cells));
  s.planner = parsePlanner(r);
  s.agents = parseAgents(r, s.world);
  s.tasks = parseTasks(r, s.world, s.agents, s.planner.secondary);
  if (s.world.numEnvComponents() > s.model.max_uncertain_cells)
    r.child("tasks").fail("has " + std::to_string(s.world.numGoalCandidates()) +
                          " uncertain goal candidates; with " +
                          std::to_string(s.world.numUncertain()) +
                          " uncertain cells that exceeds model.max_uncertain_cells = " +
                          std::to_string(s.model.max_uncertain_cells));
  if (r.has("task_generator"))
    s.task_generator = parseGenerator(r.child("task_generator"), s.agents);
  if (s.task_generator) s.task_generator->secondary = s.planner.secondary;
  return s;
}

Scenario loadScenario(const std::string& path) {
  return parseScenario(readInputFile(path, limits::kScenarioFileBytes, "scenario"), path);
}

}  // namespace dtpp
