#include "dtpp/core/loop/shared_team_state.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "dtpp/core/loop/team_state.hpp"
#include "dtpp/core/task_synthesis.hpp"

namespace dtpp {

namespace {

std::shared_ptr<const Scenario> mixedScenario(const Scenario& s, std::uint64_t seed,
                                              bool internal) {
  Scenario out = withGeneratorSeed(s, seed);
  if (!internal) {
    out.tasks.clear();
    out.task_generator.reset();
  }
  return std::make_shared<const Scenario>(std::move(out));
}

std::shared_ptr<const Scenario> withoutGenerator(const Scenario& s) {
  Scenario out = s;
  out.task_generator.reset();
  return std::make_shared<const Scenario>(std::move(out));
}

// A cell where an arrival at `task` pays (TaskBook::recordArrivals): a certain goal cell, else a
// goal candidate that truly is a goal; none for a task whose candidates are all empty.
std::optional<Cell> payingGoalCell(const TaskSpec& task, const GridWorld& world) {
  if (!task.goal.empty()) return task.goal.front();
  for (int j : task.goal_candidates)
    if (j >= 0 && j < world.numGoalCandidates() && world.goalCandidate(j).truth)
      return world.goalCandidate(j).cell;
  return std::nullopt;
}

}  // namespace

SharedTeamState::SharedTeamState(const Scenario& scenario, const Momdp& execution_model,
                                 PolicyLibrary& library, std::uint64_t seed, bool internal_tasks)
    : scenario_(mixedScenario(scenario, seed, internal_tasks)),
      book_scenario_(withoutGenerator(*scenario_)),
      execution_model_(&execution_model),
      library_(&library),
      internal_tasks_(internal_tasks),
      first_generated_id_(firstGeneratedId(*scenario_)),
      belief_(priorBelief(scenario_->world)) {
  book_.emplace(*book_scenario_, library);
  if (scenario_->task_generator)
    generator_.emplace(scenario_->world, *scenario_->task_generator, first_generated_id_);
  for (const AgentSpec& a : scenario_->agents) {
    cells_[a.id] = a.start;
    alive_.insert(a.id);
  }
}

SharedTeamState::SharedTeamState(const SharedTeamState& o)
    : scenario_(o.scenario_),
      book_scenario_(o.book_scenario_),
      execution_model_(o.execution_model_),
      library_(o.library_),
      internal_tasks_(o.internal_tasks_),
      first_generated_id_(o.first_generated_id_),
      book_(o.book_),
      generator_(o.generator_),
      t_(o.t_),
      cells_(o.cells_),
      alive_(o.alive_),
      departed_(o.departed_),
      belief_(o.belief_),
      defer_policies_(o.defer_policies_),
      prefetch_filter_(o.prefetch_filter_) {}

// TaskBook and TaskGenerator hold references (no assignment): rebuild them by copy.
SharedTeamState& SharedTeamState::operator=(const SharedTeamState& o) {
  if (this == &o) return *this;
  scenario_ = o.scenario_;
  book_scenario_ = o.book_scenario_;
  execution_model_ = o.execution_model_;
  library_ = o.library_;
  internal_tasks_ = o.internal_tasks_;
  first_generated_id_ = o.first_generated_id_;
  book_.reset();
  if (o.book_) book_.emplace(*o.book_);
  generator_.reset();
  if (o.generator_) generator_.emplace(*o.generator_);
  t_ = o.t_;
  cells_ = o.cells_;
  alive_ = o.alive_;
  departed_ = o.departed_;
  belief_ = o.belief_;
  defer_policies_ = o.defer_policies_;
  prefetch_filter_ = o.prefetch_filter_;
  return *this;
}

void SharedTeamState::deferPolicies() {
  defer_policies_ = true;
  book_->deferPolicies(true);
}

void SharedTeamState::begin() {
  t_ = 0;
  updateTasks(0);
  prefetchAhead();
}

void SharedTeamState::prefetchAhead() const {
  const int lookahead = library_->lookaheadSteps();
  if (lookahead < 1) return;
  std::vector<std::pair<Time, Time>> span;  // (t0, tf) of the tasks in the book
  for (const auto& [id, a] : book_->tasks()) span.push_back({a.task.t0, a.task.tf});
  std::optional<TaskGenerator> gen = generator_;  // a copy: the real one draws at its time
  for (Time s = t_ + 1; s <= t_ + lookahead; ++s) {
    span.erase(
        std::remove_if(span.begin(), span.end(), [s](const auto& k) { return k.second <= s; }),
        span.end());
    std::vector<TaskSpec> coming;
    for (const TaskSpec& k : book_scenario_->tasks)
      if (k.t0 == s) coming.push_back(k);
    for (const TaskSpec& k : coming) span.push_back({k.t0, k.tf});
    if (gen) {
      int n = 0;
      for (const auto& k : span) n += k.first <= s && s < k.second;
      for (const TaskSpec& k : gen->generate(s, n)) {
        span.push_back({k.t0, k.tf});
        coming.push_back(k);
      }
    }
    for (const TaskSpec& k : coming)
      if (!prefetch_filter_ || prefetch_filter_(k)) library_->prefetch(k);
  }
}

// TaskBook::update with the generator held here (so that restore() can replay it).
void SharedTeamState::updateTasks(Time t) {
  book_->update(t, aliveCells(), generator_ ? &*generator_ : nullptr);
}

bool SharedTeamState::apply(const std::map<AgentId, RobotStepInput>& inputs,
                            std::vector<CollectedReward>* paid) {
  const GridWorld& world = scenario_->world;
  const GridModelParams& params = scenario_->model;
  bool all_alive = true;
  for (const auto& [id, cell] : cells_)
    all_alive = all_alive && inputs.at(id).kind == RobotStepInput::Kind::kAlive;
  bool consistent = true;
  if (all_alive) {
    // Every robot's evidence (TeamState, dtpp_run).
    std::vector<RobotStepEvidence> evidence;
    for (const auto& [id, from] : cells_) {
      const RobotStepInput& in = inputs.at(id);
      evidence.push_back({from, in.action, in.cell, in.observation});
    }
    const TeamBeliefUpdate up =
        updateTeamBelief(*execution_model_, world, params, belief_, evidence);
    belief_ = up.posterior;
    consistent = up.consistent;
  } else {
    // updateTeamBelief's order with the evidence of robots without a planner left out: their
    // transitions and observations are unknown. Their cells still guard the flips.
    Belief b = belief_;
    std::vector<Cell> from;
    for (const auto& [id, cell] : cells_) {
      from.push_back(cell);
      const RobotStepInput& in = inputs.at(id);
      if (in.kind != RobotStepInput::Kind::kAlive) continue;
      const BeliefUpdate u = conditionOnTransition(*execution_model_, b, world.stateOf(cell),
                                                   in.action, world.stateOf(in.cell));
      consistent = consistent && u.likelihood > 0.0;
      b = u.posterior;
    }
    b = predictTeamFlips(world, params, b, from);
    for (const auto& [id, cell] : cells_) {
      const RobotStepInput& in = inputs.at(id);
      if (in.kind != RobotStepInput::Kind::kAlive) continue;
      const BeliefUpdate u = conditionOnObservation(*execution_model_, b, world.stateOf(in.cell),
                                                    in.action, in.observation);
      consistent = consistent && u.likelihood > 0.0;
      b = u.posterior;
    }
    belief_ = b;
  }
  for (auto& [id, cell] : cells_) {
    const RobotStepInput& in = inputs.at(id);
    switch (in.kind) {
      case RobotStepInput::Kind::kAlive:
        cell = in.cell;
        break;
      case RobotStepInput::Kind::kJoined:
        cell = in.cell;
        alive_.insert(id);
        departed_.erase(id);
        break;
      case RobotStepInput::Kind::kLeft:
        if (in.possible.empty())
          throw std::invalid_argument("RuntimeTeamState: a departing robot needs a cell");
        alive_.erase(id);
        departed_[id] = in.possible;
        cell = in.possible.front();
        break;
      case RobotStepInput::Kind::kAbsent:
        break;
    }
  }
  ++t_;
  std::vector<CollectedReward> collected = book_->advance(t_, aliveCells());
  if (paid) paid->insert(paid->end(), collected.begin(), collected.end());
  updateTasks(t_);
  prefetchAhead();
  return consistent;
}

bool SharedTeamState::addTask(const TaskSpec& task) {
  try {
    book_->add(task, t_, aliveCells());
  } catch (const std::invalid_argument&) {
    return false;  // id seen before
  }
  return true;
}

void SharedTeamState::restore(Time t, const std::map<AgentId, Cell>& cells,
                              const std::set<AgentId>& alive,
                              const std::map<AgentId, std::vector<Cell>>& departed,
                              const Belief& belief, const std::vector<TaskWithArrivals>& tasks) {
  const GridWorld& world = scenario_->world;
  if (t < 0) throw std::invalid_argument("state transfer: negative time");
  if (belief.size() != belief_.size()) throw std::invalid_argument("state transfer: belief size");
  for (const AgentSpec& a : scenario_->agents) {
    auto it = cells.find(a.id);
    if (it == cells.end()) throw std::invalid_argument("state transfer: a robot is missing");
    const bool is_alive = alive.count(a.id) > 0;
    auto d = departed.find(a.id);
    if (is_alive == (d != departed.end()))
      throw std::invalid_argument("state transfer: a robot is neither alive nor departed");
    std::vector<Cell> all{it->second};
    if (d != departed.end()) {
      if (d->second.empty() || d->second.front() != it->second)
        throw std::invalid_argument("state transfer: departed cells do not start at the cell");
      all = d->second;
    }
    for (const Cell& c : all)
      if (world.stateOf(c) < 0) throw std::invalid_argument("state transfer: cell not a state");
  }
  if (cells.size() != scenario_->agents.size())
    throw std::invalid_argument("state transfer: unknown robot");
  std::optional<TaskBook> book;
  book.emplace(*book_scenario_, *library_);
  book->deferPolicies(defer_policies_);
  for (const TaskWithArrivals& k : tasks) {
    for (const Cell& c : k.task.goal)
      if (world.stateOf(c) < 0) throw std::invalid_argument("state transfer: goal not a state");
    if ((k.task.goal.empty() && k.task.goal_candidates.empty()) || k.task.tf <= k.task.t0 ||
        k.task.t0 < 0)
      throw std::invalid_argument("state transfer: malformed task");
    const std::optional<Cell> goal_cell = payingGoalCell(k.task, world);
    // TaskBook::add records the candidates it finds in the goal: place the arrived ones there.
    std::map<AgentId, Cell> at_goal;
    for (AgentId a : k.arrived) {
      if (!cells.count(a) || !k.task.isCandidate(a) || t < k.task.t0 || !goal_cell)
        throw std::invalid_argument("state transfer: impossible arrival");
      at_goal[a] = *goal_cell;
    }
    try {
      book->add(k.task, t, at_goal);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument("state transfer: repeated task id");
    }
  }
  std::optional<TaskGenerator> generator;
  if (scenario_->task_generator) {
    // The generator's draws depend only on the task timeline (ids, t0, tf), never on the robots:
    // replay TaskBook::update / advance on that timeline up to t.
    generator.emplace(world, *scenario_->task_generator, first_generated_id_);
    std::vector<std::pair<Time, Time>> book_span;  // (t0, tf) of the tasks in the book
    for (Time s = 0; s <= t; ++s) {
      book_span.erase(std::remove_if(book_span.begin(), book_span.end(),
                                     [s](const auto& k) { return k.second <= s; }),
                      book_span.end());
      for (const TaskSpec& k : scenario_->tasks)
        if (k.t0 == s) book_span.push_back({k.t0, k.tf});
      int n = 0;
      for (const auto& k : book_span) n += k.first <= s && s < k.second;
      for (const TaskSpec& k : generator->generate(s, n)) book_span.push_back({k.t0, k.tf});
    }
  }
  t_ = t;
  cells_ = cells;
  alive_ = alive;
  departed_ = departed;
  belief_ = belief;
  book_.reset();
  book_.emplace(*book);
  generator_.reset();
  if (generator) generator_.emplace(*generator);
  prefetchAhead();
}

std::map<AgentId, Cell> SharedTeamState::aliveCells() const {
  std::map<AgentId, Cell> out;
  for (AgentId id : alive_) out[id] = cells_.at(id);
  return out;
}

std::vector<Cell> SharedTeamState::possibleCells(AgentId id) const {
  auto d = departed_.find(id);
  if (d != departed_.end()) return d->second;
  return {cells_.at(id)};
}

PlanningCells SharedTeamState::planningCells() const {
  PlanningCells out;
  std::set<Cell> used;
  for (AgentId id : alive_) {
    out.cells[id] = cells_.at(id);
    used.insert(cells_.at(id));
  }
  AgentId next_phantom = cells_.empty() ? 1 : cells_.rbegin()->first + 1;
  for (const auto& [id, possible] : departed_) {
    bool own = false;
    for (const Cell& c : possible) {
      if (!used.insert(c).second) continue;  // a live robot there proves it is not
      const AgentId key = own ? next_phantom++ : id;
      own = true;
      out.cells[key] = c;
      out.frozen.insert(key);
    }
  }
  return out;
}

}  // namespace dtpp
