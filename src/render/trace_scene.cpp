#include "dtpp/render/trace_scene.hpp"

#include <cmath>

#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

constexpr double kHalfPi = 1.5707963267948966;

// Heading of a move, or nothing for IDLE.
std::optional<double> actionYaw(ActionId a) {
  switch (a) {
    case grid_action::kNorth:
      return kHalfPi;
    case grid_action::kSouth:
      return -kHalfPi;
    case grid_action::kWest:
      return 2.0 * kHalfPi;
    case grid_action::kEast:
      return 0.0;
    default:
      return std::nullopt;
  }
}

std::string where(const Trace& trace, const TraceRecord& rec) {
  return trace.source + ":" + std::to_string(rec.line);
}

ActionId checkedAction(const Trace& trace, const TraceRecord& rec, size_t robot_index,
                       bool next = false) {
  const TraceRecordRobot& rb = rec.robots[robot_index];
  const std::optional<std::string>& name = next ? rb.next_action : rb.action;
  if (!name) return grid_action::kIdle;
  const ActionId a = parseGridAction(*name);
  if (a < 0)
    throw InputError(
        where(trace, rec),
        "robots[" + std::to_string(robot_index) + (next ? "].next_action" : "].action"), *name,
        "must be N, S, W, E, IDLE or null");
  return a;
}

const TraceRecordRobot* findRobot(const TraceRecord& rec, AgentId id, size_t* index) {
  for (size_t i = 0; i < rec.robots.size(); ++i)
    if (rec.robots[i].id == id) {
      *index = i;
      return &rec.robots[i];
    }
  return nullptr;
}

void checkCell(const Trace& trace, const TraceRecord& rec, const GridWorld& w, const Cell& c,
               const std::string& field) {
  if (!w.inside(c))
    throw InputError(where(trace, rec), field,
                     "[" + std::to_string(c.x) + ", " + std::to_string(c.y) + "]",
                     "is outside the scenario's " + std::to_string(w.width()) + "x" +
                         std::to_string(w.height()) + " grid");
}

// A task's uncertain goal candidates, drawn with opacity = the recorded belief that the goal is
// there (a trace without goal_belief, e.g. an old one, draws them at their prior).
void appendGoalCandidates(const Trace& trace, const TraceRecord& rec, const GridWorld& w,
                          size_t task, TaskView& tv) {
  const std::vector<int>& cands = rec.tasks[task].goal_candidates;
  for (size_t k = 0; k < cands.size(); ++k) {
    const int j = cands[k];
    if (j >= w.numGoalCandidates())
      throw InputError(
          where(trace, rec),
          "tasks[" + std::to_string(task) + "].goal_candidates[" + std::to_string(k) + "]",
          std::to_string(j),
          "the scenario has " + std::to_string(w.numGoalCandidates()) + " goal candidates");
    tv.goal.push_back(w.goalCandidate(j).cell);
    tv.goal_belief.push_back(rec.goal_belief.empty() ? w.goalCandidate(j).prior
                                                     : rec.goal_belief[j]);
  }
}

}  // namespace

GridSceneState sceneStateFromTrace(const Scenario& scenario, const Trace& trace, size_t index) {
  if (index >= trace.records.size())
    throw InputError(trace.source, "t", std::to_string(index), "no such record in the trace");
  const TraceRecord& rec = trace.records[index];
  const GridWorld& w = scenario.world;
  GridSceneState st;
  st.world = w;
  st.cell_size = scenario.cell_size;
  st.origin = {scenario.frame.origin_x, scenario.frame.origin_y};
  st.t = rec.t;
  st.name = scenario.name;

  if (static_cast<int>(rec.belief.size()) != w.numUncertain())
    throw InputError(where(trace, rec), "belief", std::to_string(rec.belief.size()) + " values",
                     "the scenario '" + scenario.source_file + "' has " +
                         std::to_string(w.numUncertain()) + " uncertain cells");
  st.belief = rec.belief;
  if (!rec.goal_belief.empty() && static_cast<int>(rec.goal_belief.size()) != w.numGoalCandidates())
    throw InputError(where(trace, rec), "goal_belief",
                     std::to_string(rec.goal_belief.size()) + " values",
                     "the scenario '" + scenario.source_file + "' has " +
                         std::to_string(w.numGoalCandidates()) + " goal candidates");

  for (size_t i = 0; i < rec.robots.size(); ++i) {
    const TraceRecordRobot& tr = rec.robots[i];
    const std::string field = "robots[" + std::to_string(i) + "]";
    const AgentSpec* spec = scenario.agent(tr.id);
    if (!spec)
      throw InputError(where(trace, rec), field + ".id", std::to_string(tr.id),
                       "no agent of scenario '" + scenario.source_file + "' has this id");
    checkCell(trace, rec, w, tr.cell, field + ".cell");
    RobotView rv;
    rv.id = tr.id;
    rv.kind = parseRobotKind(spec->kind, scenario.source_file, "agents.kind");
    rv.position = cellCenter(tr.cell, scenario.cell_size).head<2>() + st.origin;
    rv.commitment = tr.commitment;
    rv.color_index = static_cast<int>(spec - scenario.agents.data());
    checkedAction(trace, rec, i);

    // Face the next move (the recorded plan, else the next record's action); failing that, the
    // last one.
    std::optional<ActionId> next;
    if (tr.next_action) {
      next = checkedAction(trace, rec, i, true);
    } else if (index + 1 < trace.records.size()) {
      size_t j = 0;
      if (findRobot(trace.records[index + 1], tr.id, &j))
        next = checkedAction(trace, trace.records[index + 1], j);
    }
    std::optional<double> yaw;
    if (next) {
      const Cell target = actionTarget(tr.cell, *next);
      if (target != tr.cell && w.inside(target)) rv.next_cell = target;
      yaw = actionYaw(*next);
    }
    for (size_t k = index + 1; !yaw && k-- > 0;) {
      size_t j = 0;
      if (findRobot(trace.records[k], tr.id, &j))
        yaw = actionYaw(checkedAction(trace, trace.records[k], j));
    }
    rv.yaw = yaw.value_or(0.0);
    st.robots.push_back(rv);
  }

  for (size_t i = 0; i < rec.tasks.size(); ++i) {
    const TraceRecordTask& tt = rec.tasks[i];
    TaskView tv;
    tv.id = tt.id;
    tv.time_left = tt.time_left;
    for (size_t g = 0; g < tt.goal.size(); ++g)
      checkCell(trace, rec, w, tt.goal[g],
                "tasks[" + std::to_string(i) + "].goal[" + std::to_string(g) + "]");
    tv.goal = tt.goal;
    tv.goal_belief.assign(tt.goal.size(), 1.0);
    appendGoalCandidates(trace, rec, w, i, tv);
    st.tasks.push_back(tv);
  }
  return st;
}

GridSceneState initialSceneState(const Scenario& scenario) {
  GridSceneState st;
  st.world = scenario.world;
  st.cell_size = scenario.cell_size;
  st.origin = {scenario.frame.origin_x, scenario.frame.origin_y};
  st.t = 0;
  st.name = scenario.name;
  for (int i = 0; i < scenario.world.numUncertain(); ++i)
    st.belief.push_back(scenario.world.priorBlocked(i));
  for (const AgentSpec& a : scenario.agents) {
    RobotView rv;
    rv.id = a.id;
    rv.color_index = static_cast<int>(&a - scenario.agents.data());
    rv.kind = parseRobotKind(a.kind, scenario.source_file, "agents.kind");
    rv.position = cellCenter(a.start, scenario.cell_size).head<2>() + st.origin;
    st.robots.push_back(rv);
  }
  for (const TaskSpec& t : scenario.tasks) {
    if (!t.activeAt(0)) continue;
    TaskView tv{t.id, t.goal, t.tf, std::vector<double>(t.goal.size(), 1.0)};
    // Uncertain goal candidates at their prior (opacity = belief that the goal is there).
    for (int j : t.goal_candidates) {
      tv.goal.push_back(scenario.world.goalCandidate(j).cell);
      tv.goal_belief.push_back(scenario.world.goalCandidate(j).prior);
    }
    st.tasks.push_back(std::move(tv));
  }
  return st;
}

}  // namespace dtpp
