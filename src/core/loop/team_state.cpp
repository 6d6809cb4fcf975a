#include "dtpp/core/loop/team_state.hpp"

#include <cstring>

#include "dtpp/core/task_synthesis.hpp"

namespace dtpp {

Scenario withGeneratorSeed(const Scenario& s, std::uint64_t run_seed) {
  Scenario out = s;
  if (out.task_generator) {
    SplitMix64 mix(out.task_generator->seed ^ (run_seed * 0x9E3779B97F4A7C15ULL));
    out.task_generator->seed = mix.next();
  }
  return out;
}

std::pair<int, int> countCollisions(const std::map<AgentId, Cell>& before,
                                    const std::map<AgentId, Cell>& after) {
  int vertex = 0, swap = 0;
  for (auto i = after.begin(); i != after.end(); ++i)
    for (auto j = std::next(i); j != after.end(); ++j) {
      if (i->second == j->second) ++vertex;
      if (i->second != j->second && i->second == before.at(j->first) &&
          j->second == before.at(i->first))
        ++swap;
    }
  return {vertex, swap};
}

TeamState::TeamState(const Scenario& scenario, const Momdp& execution_model, PolicyLibrary& library,
                     std::uint64_t seed)
    : execution_model_(execution_model), state_(scenario, execution_model, library, seed, true) {}

void TeamState::begin() {
  state_.begin();
}

StepEffects TeamState::apply(const StepOutcome& outcome) {
  StepEffects fx;
  std::map<AgentId, RobotStepInput> inputs;
  for (const auto& [id, from] : cells()) {
    RobotStepInput& in = inputs[id];
    in.kind = RobotStepInput::Kind::kAlive;
    in.action = outcome.actions.at(id);
    in.cell = outcome.cells.at(id);
    in.observation = outcome.observations.at(id);
    if (in.action != execution_model_.idleAction()) fx.cost += scenario().model.move_cost;
  }
  std::tie(fx.vertex_collisions, fx.swap_collisions) = countCollisions(cells(), outcome.cells);
  fx.belief_consistent = state_.apply(inputs, &fx.paid);
  return fx;
}

namespace {
struct Fnv {
  std::uint64_t h = 1469598103934665603ULL;
  void add(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= (v >> (8 * i)) & 0xFF;
      h *= 1099511628211ULL;
    }
  }
  void add(double d) {
    std::uint64_t v;
    std::memcpy(&v, &d, sizeof v);
    add(v);
  }
  void add(int v) { add(static_cast<std::uint64_t>(static_cast<std::int64_t>(v))); }
};
}  // namespace

std::uint64_t TeamState::beliefDigest() const {
  Fnv f;
  for (int e = 0; e < belief().size(); ++e) f.add(belief()[e]);
  return f.h;
}

std::uint64_t TeamState::taskDigest() const {
  Fnv f;
  for (const auto& [id, a] : book().tasks()) {
    f.add(id);
    f.add(a.task.t0);
    f.add(a.task.tf);
    for (const Cell& c : a.task.goal) {
      f.add(c.x);
      f.add(c.y);
    }
    for (double r : a.task.reward) f.add(r);
    for (AgentId c : a.task.candidates) f.add(c);
    for (AgentId c : a.arrived) f.add(-c - 1);
  }
  return f.h;
}

}  // namespace dtpp
