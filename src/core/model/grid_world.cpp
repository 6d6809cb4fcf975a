#include "dtpp/core/grid_world.hpp"

#include <string>

#include "dtpp/core/error.hpp"

namespace dtpp {

const char* gridActionName(ActionId a) {
  static const char* const kNames[] = {"N", "S", "W", "E", "IDLE"};
  return (a >= 0 && a < grid_action::kCount) ? kNames[a] : "?";
}

ActionId parseGridAction(const std::string& name) {
  for (ActionId a = 0; a < grid_action::kCount; ++a)
    if (name == gridActionName(a)) return a;
  return -1;
}

Cell actionTarget(const Cell& from, ActionId a) {
  switch (a) {
    case grid_action::kNorth:
      return {from.x, from.y + 1};
    case grid_action::kSouth:
      return {from.x, from.y - 1};
    case grid_action::kWest:
      return {from.x - 1, from.y};
    case grid_action::kEast:
      return {from.x + 1, from.y};
    default:
      return from;
  }
}

GridWorld::GridWorld(int width, int height, std::vector<CellKind> kinds,
                     std::vector<bool> truly_blocked, std::vector<double> prior_blocked)
    : width_(width), height_(height), kinds_(std::move(kinds)) {
  const size_t n = static_cast<size_t>(width) * height;
  if (width <= 0 || height <= 0 || kinds_.size() != n || truly_blocked.size() != n ||
      prior_blocked.size() != n)
    throw ModelError("GridWorld: inconsistent dimensions");
  state_of_.assign(n, -1);
  uncertain_of_.assign(n, -1);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t i = static_cast<size_t>(y) * width + x;
      if (kinds_[i] == CellKind::kObstacle) continue;
      state_of_[i] = static_cast<StateId>(state_cells_.size());
      state_cells_.push_back({x, y});
      if (kinds_[i] == CellKind::kUncertain) {
        uncertain_of_[i] = static_cast<int>(uncertain_cells_.size());
        uncertain_cells_.push_back({x, y});
        priors_.push_back(prior_blocked[i]);
        truth_.push_back(truly_blocked[i]);
      }
    }
}

EnvId GridWorld::trueEnv() const {
  EnvId e = 0;
  for (int i = 0; i < numUncertain(); ++i)
    if (truth_[i]) e |= (1 << i);
  for (int j = 0; j < numGoalCandidates(); ++j)
    if (goal_candidates_[j].truth) e |= (1 << goalBit(j));
  return e;
}

void GridWorld::setGoalCandidates(std::vector<GoalCandidate> candidates) {
  for (const GoalCandidate& g : candidates)
    if (stateOf(g.cell) < 0 || kind(g.cell) != CellKind::kFree || g.prior < 0.0 || g.prior > 1.0)
      throw ModelError("GridWorld: a goal candidate must be a free cell with a prior in [0, 1]");
  goal_candidates_ = std::move(candidates);
}

bool moveAllowed(const GridWorld& world, const Cell& from, ActionId a, EnvId e) {
  if (a == grid_action::kIdle) return false;
  const Cell to = actionTarget(from, a);
  if (world.stateOf(to) < 0) return false;  // border or known obstacle
  const int u = world.uncertainIndexOf(to);
  return u < 0 || !envBlocked(e, u);
}

namespace {

Distribution stateTransition(const GridWorld& w, const GridModelParams& p, StateId s, ActionId a,
                             EnvId e) {
  const Cell from = w.cellOf(s);
  if (!moveAllowed(w, from, a, e)) return {{s, 1.0}};
  const StateId to = w.stateOf(actionTarget(from, a));
  if (p.move_failure_probability <= 0.0) return {{to, 1.0}};
  return {{to, 1.0 - p.move_failure_probability}, {s, p.move_failure_probability}};
}

// Uncertain cells farther than the guard distance from s (bit i: cell i may flip).
int flippableMask(const GridWorld& w, const GridModelParams& p, StateId s) {
  int mask = 0;
  for (int i = 0; i < w.numUncertain(); ++i)
    if (manhattanDistance(w.cellOf(s), w.uncertainCell(i)) > p.flip_guard_distance) mask |= 1 << i;
  return mask;
}

// Each uncertain cell in `mask` flips independently.
Distribution envTransition(const GridWorld& w, const GridModelParams& p, int mask, EnvId e) {
  std::vector<int> flippable;
  for (int i = 0; i < w.numUncertain(); ++i)
    if ((mask >> i) & 1) flippable.push_back(i);
  if (p.flip_probability <= 0.0 || flippable.empty()) return {{e, 1.0}};
  Distribution out;
  const int k = static_cast<int>(flippable.size());
  for (int mask = 0; mask < (1 << k); ++mask) {
    EnvId next = e;
    double prob = 1.0;
    for (int j = 0; j < k; ++j) {
      const bool flip = (mask >> j) & 1;
      prob *= flip ? p.flip_probability : 1.0 - p.flip_probability;
      if (flip) next ^= (1 << flippable[j]);
    }
    if (prob > 0.0) out.push_back({next, prob});
  }
  return out;
}

// Per-cell independent observations; accuracy depends on the distance from the new cell.
Distribution observation(const GridWorld& w, const GridModelParams& p, StateId s_next, EnvId e) {
  Distribution out{{0, 1.0}};
  for (int i = 0; i < w.numUncertain(); ++i) {
    const double acc = p.accuracy(manhattanDistance(w.cellOf(s_next), w.uncertainCell(i)));
    const int truth_bit = envBlocked(e, i) ? (1 << i) : 0;
    Distribution grown;
    for (const Outcome& o : out) {
      if (acc > 0.0) grown.push_back({o.index | truth_bit, o.probability * acc});
      if (acc < 1.0) grown.push_back({o.index | ((1 << i) ^ truth_bit), o.probability * (1 - acc)});
    }
    out.swap(grown);
  }
  for (int j = 0; j < w.numGoalCandidates(); ++j) {
    const int bit = w.goalBit(j);
    const double acc = p.goalAccuracy(manhattanDistance(w.cellOf(s_next), w.goalCandidate(j).cell));
    const int truth_bit = envBlocked(e, bit) ? (1 << bit) : 0;
    Distribution grown;
    for (const Outcome& o : out) {
      if (acc > 0.0) grown.push_back({o.index | truth_bit, o.probability * acc});
      if (acc < 1.0)
        grown.push_back({o.index | ((1 << bit) ^ truth_bit), o.probability * (1 - acc)});
    }
    out.swap(grown);
  }
  return out;
}

void checkParams(const GridWorld& w, const GridModelParams& p) {
  if (w.numEnvComponents() > p.max_uncertain_cells)
    throw ModelError("grid MOMDP: " + std::to_string(w.numUncertain()) + " uncertain cells and " +
                     std::to_string(w.numGoalCandidates()) +
                     " goal candidates exceed model.max_uncertain_cells = " +
                     std::to_string(p.max_uncertain_cells));
  auto in01 = [](double v) { return v >= 0.0 && v <= 1.0; };
  bool ok = in01(p.move_failure_probability) && p.move_failure_probability < 1.0 &&
            in01(p.accuracy_beyond) && in01(p.flip_probability) && p.move_cost >= 0.0;
  for (double a : p.accuracy_by_distance) ok = ok && in01(a);
  for (double a : p.goal_accuracy_by_distance) ok = ok && in01(a);
  ok = ok && in01(p.goal_accuracy_beyond);
  if (!ok) throw ModelError("grid MOMDP: a probability parameter is outside [0, 1]");
}

}  // namespace

Momdp buildGridMomdp(const GridWorld& w, const GridModelParams& p) {
  checkParams(w, p);
  const int num_envs = 1 << w.numEnvComponents();
  Momdp m(w.numStates(), num_envs, grid_action::kCount, num_envs, grid_action::kIdle);
  // T_e depends on s only through the flippable cells: one table per mask.
  std::vector<std::vector<Distribution>> env_by_mask(num_envs);
  for (StateId s = 0; s < w.numStates(); ++s) {
    const int mask = flippableMask(w, p, s);
    if (env_by_mask[mask].empty())
      for (EnvId e = 0; e < num_envs; ++e)
        env_by_mask[mask].push_back(envTransition(w, p, mask, e));
    for (EnvId e = 0; e < num_envs; ++e) {
      for (ActionId a = 0; a < grid_action::kCount; ++a)
        m.setStateTransition(s, a, e, stateTransition(w, p, s, a, e));
      m.setEnvTransition(s, e, 0, env_by_mask[mask][e]);
      m.setObservation(s, e, 0, observation(w, p, s, e));
    }
  }
  const double move_cost = p.move_cost;
  m.setCost([move_cost](StateId, ActionId a, StateId,
                        ObsId) { return a == grid_action::kIdle ? 0.0 : move_cost; },
            /*observation_independent=*/true);
  m.finalize();
  return m;
}

}  // namespace dtpp
