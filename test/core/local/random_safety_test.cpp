// Zero collisions of either kind over >= 100,000 closed-loop steps of dense random
// configurations (paper Algorithm 4 with local resolution): random maps, a head-on corridor with
// a bay, a swap square and the Segway dead end where an arrived robot has to make room.
//
// Truth is independent of the solver: every step, every pair of robots is checked over every
// outcome with positive probability under every environment the belief allows and the true one,
// in the planning model (move failures) and in the execution model, and the sampled execution
// is checked for shared cells and swaps.

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "dtpp/core/belief.hpp"
#include "dtpp/core/grid_world.hpp"
#include "dtpp/core/local/delta_reward.hpp"
#include "dtpp/core/local/local_resolver.hpp"
#include "dtpp/core/local/step_conflict.hpp"
#include "dtpp/core/synthesis.hpp"

namespace dtpp {
namespace {

GridWorld gridFromRows(const std::vector<std::string>& rows, std::mt19937_64& rng) {
  // rows[0] is the top row; '#' obstacle, '?' uncertain (truth drawn at random), '.' free.
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<CellKind> kinds(n, CellKind::kFree);
  std::vector<bool> truth(n, false);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const char c = rows[h - 1 - y][x];
      const size_t i = static_cast<size_t>(y) * w + x;
      kinds[i] = c == '#' ? CellKind::kObstacle : c == '?' ? CellKind::kUncertain : CellKind::kFree;
      truth[i] = c == '?' && (rng() & 1);
    }
  return GridWorld(w, h, kinds, truth, std::vector<double>(n, 0.5));
}

struct MapCase {
  std::string name;
  GridWorld world;
  std::vector<std::vector<StateId>> goals;  // goal sets tasks are drawn from
  int min_robots = 2, max_robots = 6;
};

std::vector<MapCase> makeMaps(std::mt19937_64& rng) {
  std::vector<MapCase> maps;
  auto add = [&](const std::string& name, const std::vector<std::string>& rows,
                 const std::vector<std::vector<Cell>>& goal_cells, int lo, int hi) {
    MapCase mc{name, gridFromRows(rows, rng), {}, lo, hi};
    for (const auto& g : goal_cells) {
      std::vector<StateId> set;
      for (const Cell& c : g) set.push_back(mc.world.stateOf(c));
      mc.goals.push_back(set);
    }
    maps.push_back(std::move(mc));
  };
  add("open 5x4", {".....", ".#...", "...?.", "....."}, {{{0, 0}}, {{4, 3}}, {{2, 2}}}, 3, 8);
  add("rooms 6x5", {"..#...", "..#.?.", "......", "?.#...", "..#..."},
      {{{0, 4}}, {{5, 0}}, {{3, 2}}}, 3, 8);
  add("maze 7x4", {"...#...", ".#.#.#.", ".#...#.", "...#..."}, {{{6, 3}}, {{0, 0}}, {{3, 1}}}, 3,
      7);
  // Head-on: a corridor with one bay above its middle; goals at both ends.
  add("corridor", {"###.###", "......."}, {{{0, 0}}, {{6, 0}}}, 2, 4);
  // Swap square: robots want the diagonal or the neighbouring cell.
  add("square", {"..", ".."}, {{{0, 0}}, {{1, 1}}, {{0, 1}}, {{1, 0}}}, 2, 3);
  // Segway dead end: goal region of two cells at the end of a corridor.
  add("dead end", {"......"}, {{{4, 0}, {5, 0}}}, 2, 4);
  return maps;
}

struct Robot {
  AgentId id;
  StateId state;
  int goal = -1;  // index into MapCase::goals, -1 uncommitted
  int steps_to_go = 0;
};

struct Totals {
  long steps = 0, pair_checks = 0, components = 0, largest = 0;
  long possible_conflicts = 0, collisions = 0, swaps = 0, disagreements = 0;
  long make_room = 0, budget_exhausted = 0, recourse_used = 0, belief_failures = 0;
};

void runEpisode(const MapCase& mc, const Momdp& plan_model, const Momdp& exec_model,
                std::map<int, TaskPolicyPtr>& policies, const LocalResolver& solver,
                std::mt19937_64& rng, int num_steps, Totals& tot) {
  const GridWorld& w = mc.world;
  const Belief prior = productBelief(std::vector<double>(w.numUncertain(), 0.5));
  Belief belief = prior;
  const EnvId truth = w.trueEnv();
  constexpr int kPolicyHorizon = 12;
  auto policyFor = [&](int g) {
    auto it = policies.find(g);
    if (it == policies.end()) {
      SynthesisOptions so;
      so.max_belief_points = 8;
      it = policies
               .emplace(g, synthesizePolicy(plan_model, mc.goals[g], kPolicyHorizon, prior, {}, so))
               .first;
    }
    return it->second;
  };
  auto inGoal = [&](int g, StateId s) {
    return g >= 0 && std::find(mc.goals[g].begin(), mc.goals[g].end(), s) != mc.goals[g].end();
  };

  // Dense start: distinct random free cells.
  std::vector<StateId> cells(w.numStates());
  for (StateId s = 0; s < w.numStates(); ++s) cells[s] = s;
  std::shuffle(cells.begin(), cells.end(), rng);
  std::uniform_int_distribution<int> count(mc.min_robots,
                                           std::min(mc.max_robots, w.numStates() - 1));
  const int n = count(rng);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> pick_goal(0, static_cast<int>(mc.goals.size()) - 1),
      togo(2, 10);
  std::vector<Robot> robots;
  for (int i = 0; i < n; ++i) robots.push_back({3 * i + 1, cells[i], -1, 0});
  auto assign = [&](Robot& r) {
    if (u(rng) < 0.8) {
      r.goal = pick_goal(rng);
      r.steps_to_go = togo(rng);
    } else {
      r.goal = -1;
    }
  };
  for (Robot& r : robots) assign(r);

  LocalResolutionOptions opt;
  opt.lookahead = 1 + static_cast<int>(rng() % 3);
  opt.first_step_recourse = u(rng) < 0.35;
  opt.node_budget = 20000;
  opt.collisions_under_all_envs = u(rng) < 0.1;

  std::vector<std::pair<int, StateId>> vacated;
  for (int t = 0; t < num_steps; ++t) {
    // Commitments expire at the deadline; an arrived robot sometimes stops (uncommitted).
    for (Robot& r : robots) {
      if (r.goal >= 0 && r.steps_to_go == 0) assign(r);
      if (r.goal >= 0 && inGoal(r.goal, r.state) && u(rng) < 0.3) r.goal = -1;
      if (r.goal < 0 && u(rng) < 0.05) assign(r);
    }
    std::vector<StateId> states;
    for (const Robot& r : robots) states.push_back(r.state);
    std::vector<ActionId> actions(n, plan_model.idleAction());
    for (const auto& comp : solver.partition(states)) {
      ++tot.components;
      tot.largest = std::max<long>(tot.largest, static_cast<long>(comp.size()));
      if (comp.size() == 1) {
        const Robot& r = robots[comp[0]];
        if (r.goal >= 0)
          actions[comp[0]] = policyFor(r.goal)->evaluate(r.steps_to_go, r.state, belief).action;
        continue;
      }
      std::vector<LocalRobot> local;
      for (int i : comp) {
        const Robot& r = robots[i];
        LocalRobot lr{r.id, r.state, nullptr, 0, 0.0};
        if (r.goal >= 0) {
          lr.policy = policyFor(r.goal);
          lr.steps_to_go = r.steps_to_go;
          std::vector<double> others;
          for (const Robot& o : robots)
            if (o.id != r.id && o.goal == r.goal)
              others.push_back(
                  policyFor(o.goal)->evaluate(o.steps_to_go, o.state, belief).reach_probability);
          lr.delta_reward = localDeltaReward({0.0, 10.0, 18.0}, others);
        }
        local.push_back(lr);
      }
      const LocalResolutionResult res = solver.resolve(local, belief, opt);
      tot.budget_exhausted += res.status == LocalResolutionStatus::kBudgetExhausted;
      tot.recourse_used += res.stats.used_recourse;
      for (size_t k = 0; k < comp.size(); ++k) actions[comp[k]] = res.actions[k];
    }

    // Independent check over every possible outcome, both models.
    std::vector<std::set<StateId>> possible(n);
    for (int i = 0; i < n; ++i) {
      for (EnvId e = 0; e < plan_model.numEnvs(); ++e) {
        if (!(belief[e] > 0.0) && e != truth) continue;
        for (const Outcome& o : plan_model.stateTransition(states[i], actions[i], e))
          if (o.probability > 0.0) possible[i].insert(o.index);
      }
      for (const Outcome& o : exec_model.stateTransition(states[i], actions[i], truth))
        if (o.probability > 0.0) possible[i].insert(o.index);
    }
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        ++tot.pair_checks;
        bool bad = false;
        for (StateId s : possible[i]) bad = bad || possible[j].count(s) > 0;
        bad = bad || (possible[i].count(states[j]) > 0 && possible[j].count(states[i]) > 0);
        tot.possible_conflicts += bad;
      }
    tot.disagreements += findStepConflict(plan_model, states, actions, &belief).has_value();

    // Execute in the execution model, then update the belief (static environment).
    std::vector<StateId> next(n);
    for (int i = 0; i < n; ++i) {
      const Distribution& d = exec_model.stateTransition(states[i], actions[i], truth);
      double x = u(rng);
      next[i] = d.back().index;
      for (const Outcome& o : d)
        if ((x -= o.probability) < 0.0) {
          next[i] = o.index;
          break;
        }
    }
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        tot.collisions += next[i] == next[j];
        tot.swaps += next[i] == states[j] && next[j] == states[i];
      }
    // The Segway manoeuvre: a robot standing in another committed robot's goal set leaves its
    // cell, and that robot takes the cell in the same or the next step.
    std::vector<std::pair<int, StateId>> waiting;  // (robot, cell) pairs to watch next step
    for (const auto& [j, cell] : vacated)
      if (next[j] == cell) ++tot.make_room;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (i != j && robots[j].goal >= 0 && inGoal(robots[j].goal, states[i]) &&
            !inGoal(robots[j].goal, states[j]) && next[i] != states[i]) {
          if (next[j] == states[i])
            ++tot.make_room;
          else
            waiting.emplace_back(j, states[i]);
        }
    vacated.swap(waiting);
    for (int i = 0; i < n; ++i) {
      BeliefUpdate bt = conditionOnTransition(plan_model, belief, states[i], actions[i], next[i]);
      const Distribution& od = plan_model.observation(next[i], truth, actions[i]);
      double x = u(rng);
      ObsId o = od.back().index;
      for (const Outcome& oc : od)
        if ((x -= oc.probability) < 0.0) {
          o = oc.index;
          break;
        }
      BeliefUpdate bo = conditionOnObservation(plan_model, bt.posterior, next[i], actions[i], o);
      if (bt.likelihood <= 0.0 || bo.likelihood <= 0.0) ++tot.belief_failures;
      belief = bo.posterior;
      robots[i].state = next[i];
      if (robots[i].goal >= 0) --robots[i].steps_to_go;
    }
    ++tot.steps;
  }
}

TEST(LocalSafety, NoCollisionsInRandomDenseClosedLoop) {
  std::mt19937_64 rng(20240611);
  const std::vector<MapCase> maps = makeMaps(rng);
  // Per map: the planning model with the paper's move failures, the deterministic model (used to
  // execute, and also to plan with, where only the swap rule keeps robots from exchanging cells).
  struct Models {
    Momdp failing, deterministic;
  };
  std::vector<Models> models;
  std::vector<std::map<int, TaskPolicyPtr>> policies(2 * maps.size());
  for (const MapCase& mc : maps) {
    GridModelParams plan;
    plan.flip_probability = 0.0;  // static environment: the belief stays exact
    GridModelParams exec = plan;
    exec.move_failure_probability = 0.0;
    models.push_back({buildGridMomdp(mc.world, plan), buildGridMomdp(mc.world, exec)});
  }
  std::vector<LocalResolver> failing_solvers, deterministic_solvers;
  for (const Models& m : models) {
    failing_solvers.emplace_back(m.failing);
    deterministic_solvers.emplace_back(m.deterministic);
  }

  Totals tot;
  std::vector<long> make_room(maps.size(), 0);
  constexpr int kEpisodes = 1680, kSteps = 60;
  for (int ep = 0; ep < kEpisodes; ++ep) {
    const size_t k = ep % maps.size();
    const long before = tot.make_room;
    switch ((ep / maps.size()) % 3) {
      case 0:  // plan and execute with move failures
        runEpisode(maps[k], models[k].failing, models[k].failing, policies[k], failing_solvers[k],
                   rng, kSteps, tot);
        break;
      case 1:  // plan with failures, execute deterministically (the paper's setting)
        runEpisode(maps[k], models[k].failing, models[k].deterministic, policies[k],
                   failing_solvers[k], rng, kSteps, tot);
        break;
      default:  // deterministic throughout
        runEpisode(maps[k], models[k].deterministic, models[k].deterministic,
                   policies[maps.size() + k], deterministic_solvers[k], rng, kSteps, tot);
    }
    make_room[k] += tot.make_room - before;
  }
  RecordProperty("steps", std::to_string(tot.steps));
  std::printf(
      "steps %ld, pair checks %ld, components %ld (largest %ld), budget exhausted %ld, "
      "recourse used %ld, make-room events %ld (dead end %ld)\n",
      tot.steps, tot.pair_checks, tot.components, tot.largest, tot.budget_exhausted,
      tot.recourse_used, tot.make_room, make_room.back());
  EXPECT_GE(tot.steps, 100000);
  EXPECT_EQ(tot.possible_conflicts, 0);
  EXPECT_EQ(tot.collisions, 0);
  EXPECT_EQ(tot.swaps, 0);
  EXPECT_EQ(tot.disagreements, 0);
  EXPECT_EQ(tot.belief_failures, 0);
  EXPECT_GE(tot.largest, 5);           // dense enough to form large components
  EXPECT_GT(tot.budget_exhausted, 0);  // the fallback path is exercised
  EXPECT_GT(tot.recourse_used, 0);
  EXPECT_GT(make_room.back(), 0);  // robots do make room in the dead end
}

}  // namespace
}  // namespace dtpp
