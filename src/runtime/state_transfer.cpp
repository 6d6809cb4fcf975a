#include "dtpp/runtime/state_transfer.hpp"

#include <set>
#include <stdexcept>

#include "dtpp/runtime/task_wire.hpp"

namespace dtpp {

namespace {

// One fact about a robot carried by a supplement.
struct Fact {
  Cell cell;
  std::optional<TaskId> arrived_at;
};

}  // namespace

std::vector<StateTransferPart> encodeStateTransfer(const RuntimeTeamState& state,
                                                   const Assignment& assignment, AgentId receiver) {
  StateTransferPart main;
  main.receiver = receiver;
  main.step = state.time() + 1;
  main.task_digest = state.taskDigest();
  main.state_digest = state.stateDigest();
  for (const auto& [id, active] : state.book().tasks()) main.tasks.push_back(active.task);
  for (int e = 0; e < state.belief().size(); ++e) main.belief.push_back(state.belief()[e]);
  std::map<AgentId, std::vector<Fact>> facts;
  for (const auto& [id, cell] : state.cells()) {
    auto a = assignment.find(id);
    main.robots.push_back({id, cell, a != assignment.end() ? a->second : std::nullopt});
  }
  for (const auto& [task, active] : state.book().tasks())
    for (AgentId r : active.arrived) facts[r].push_back({state.cells().at(r), task});
  for (const auto& [id, possible] : state.departed())
    for (const Cell& c : possible) facts[id].push_back({c, std::nullopt});
  std::vector<StateTransferPart> parts{main};
  for (std::size_t j = 0;; ++j) {
    StateTransferPart s;
    s.receiver = receiver;
    s.step = main.step;
    s.index = static_cast<std::int64_t>(j + 1);
    std::set<TaskId> used;
    for (const auto& [id, list] : facts) {
      if (j >= list.size()) continue;
      s.facts.push_back({id, list[j].cell, list[j].arrived_at});
      if (list[j].arrived_at) used.insert(*list[j].arrived_at);
    }
    if (s.facts.empty()) break;
    for (TaskId id : used) s.tasks.push_back(state.book().tasks().at(id).task);
    parts.push_back(s);
  }
  return parts;
}

void StateTransferAssembler::clear() {
  sender_ = -1;
  step_ = -1;
  main_.reset();
  supplements_.clear();
}

bool StateTransferAssembler::add(const StateTransferPart& part) {
  if (part.sender != sender_ || part.step != step_) {
    clear();
    sender_ = part.sender;
    step_ = part.step;
  }
  if (part.index > 0) return supplements_.insert_or_assign(part.index, part).second;
  const bool fresh = !main_;
  main_ = part;
  return fresh;
}

bool StateTransferAssembler::tryRestore(RuntimeTeamState& state, Assignment& assignment) const {
  if (!main_ || main_->step < 1) return false;
  const StateTransferPart& m = *main_;
  std::map<AgentId, Cell> cells;
  Assignment commitments;
  for (const TransferRobot& r : m.robots) {
    cells[r.id] = r.cell;
    commitments[r.id] = r.commitment;
  }
  std::map<TaskId, TaskWithArrivals> tasks;
  for (const TaskSpec& t : m.tasks) tasks[t.id].task = t;
  std::map<AgentId, std::vector<Cell>> departed;
  for (const auto& [j, s] : supplements_) {
    (void)j;
    for (const TransferFact& f : s.facts) {
      const AgentId r = f.robot;
      auto c = cells.find(r);
      if (c == cells.end()) return false;
      if (f.arrived_at) {
        auto k = tasks.find(*f.arrived_at);
        if (k == tasks.end()) return false;
        k->second.arrived.insert(r);
      } else if (f.cell == c->second) {
        departed[r].insert(departed[r].begin(), f.cell);
      } else {
        departed[r].push_back(f.cell);
      }
    }
  }
  std::set<AgentId> alive;
  for (const auto& [id, cell] : cells)
    if (!departed.count(id)) alive.insert(id);
  Belief belief(static_cast<Eigen::Index>(m.belief.size()));
  for (std::size_t e = 0; e < m.belief.size(); ++e)
    belief[static_cast<Eigen::Index>(e)] = m.belief[e];
  std::vector<TaskWithArrivals> task_list;
  for (auto& [id, t] : tasks) {
    if (checkTask(t.task, state.scenario())) return false;
    task_list.push_back(t);
  }
  RuntimeTeamState rebuilt = state;
  try {
    rebuilt.restore(m.step - 1, cells, alive, departed, belief, task_list);
  } catch (const std::exception&) {
    return false;  // inconsistent or incomplete (e.g. a departed robot's cell not yet known)
  }
  if (rebuilt.taskDigest() != m.task_digest || rebuilt.stateDigest() != m.state_digest)
    return false;
  state = rebuilt;
  assignment = commitments;
  return true;
}

}  // namespace dtpp
