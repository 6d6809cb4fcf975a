#include "dtpp/runtime/state_transfer.hpp"

#include <stdexcept>

#include "dtpp/runtime/task_wire.hpp"

namespace dtpp {

namespace {

constexpr std::int32_t kNoTask = dtpp_lcm::state_transfer_t::NO_TASK;

bool isSupplement(const dtpp_lcm::state_transfer_t& m) {
  return m.task_digest == 0 && m.belief_digest >= 1 && m.belief.size() == 1;
}

// One fact about a robot carried by a supplement entry.
struct Fact {
  dtpp_lcm::cell_t cell;
  std::int32_t commitment;
};

}  // namespace

std::vector<dtpp_lcm::state_transfer_t> encodeStateTransfer(const RuntimeTeamState& state,
                                                            const Assignment& assignment,
                                                            AgentId receiver) {
  dtpp_lcm::state_transfer_t main{};
  main.receiver = receiver;
  main.step = state.time() + 1;
  main.task_digest = state.taskDigest();
  main.belief_digest = state.stateDigest();
  std::map<TaskId, dtpp_lcm::task_t> wire_tasks;
  for (const auto& [id, active] : state.book().tasks()) {
    wire_tasks[id] = toLcmTask(active.task);
    main.tasks.push_back(wire_tasks[id]);
  }
  for (int e = 0; e < state.belief().size(); ++e) main.belief.push_back(state.belief()[e]);
  std::map<AgentId, std::vector<Fact>> facts;
  for (const auto& [id, cell] : state.cells()) {
    main.robots.push_back(id);
    main.cells.push_back({cell.x, cell.y});
    auto a = assignment.find(id);
    main.commitments.push_back(a != assignment.end() && a->second ? *a->second : kNoTask);
  }
  for (const auto& [task, active] : state.book().tasks())
    for (AgentId r : active.arrived) {
      const Cell& c = state.cells().at(r);
      facts[r].push_back({{c.x, c.y}, task});
    }
  for (const auto& [id, possible] : state.departed())
    for (const Cell& c : possible) facts[id].push_back({{c.x, c.y}, kNoTask});
  std::vector<dtpp_lcm::state_transfer_t> parts{main};
  for (std::size_t j = 0;; ++j) {
    dtpp_lcm::state_transfer_t s{};
    s.receiver = receiver;
    s.step = main.step;
    s.task_digest = 0;
    s.belief_digest = static_cast<std::int64_t>(j + 1);
    s.belief = {1.0};
    std::map<TaskId, dtpp_lcm::task_t> used;
    for (const auto& [id, list] : facts) {
      if (j >= list.size()) continue;
      s.robots.push_back(id);
      s.cells.push_back(list[j].cell);
      s.commitments.push_back(list[j].commitment);
      if (list[j].commitment != kNoTask)
        used[list[j].commitment] = wire_tasks.at(list[j].commitment);
    }
    if (s.robots.empty()) break;
    for (const auto& [id, t] : used) s.tasks.push_back(t);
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

bool StateTransferAssembler::add(const dtpp_lcm::state_transfer_t& part) {
  if (part.header.sender != sender_ || part.step != step_) {
    clear();
    sender_ = part.header.sender;
    step_ = part.step;
  }
  if (isSupplement(part)) return supplements_.insert_or_assign(part.belief_digest, part).second;
  const bool fresh = !main_;
  main_ = part;
  return fresh;
}

bool StateTransferAssembler::tryRestore(RuntimeTeamState& state, Assignment& assignment) const {
  if (!main_ || main_->step < 1) return false;
  const dtpp_lcm::state_transfer_t& m = *main_;
  std::map<AgentId, Cell> cells;
  Assignment commitments;
  for (std::size_t i = 0; i < m.robots.size(); ++i) {
    cells[m.robots[i]] = {m.cells[i].x, m.cells[i].y};
    commitments[m.robots[i]] =
        m.commitments[i] == kNoTask ? std::nullopt : std::optional<TaskId>(m.commitments[i]);
  }
  std::map<TaskId, TaskWithArrivals> tasks;
  for (const auto& t : m.tasks) tasks[t.id].task = fromLcmTask(t);
  std::map<AgentId, std::vector<Cell>> departed;
  for (const auto& [j, s] : supplements_) {
    (void)j;
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
      const AgentId r = s.robots[i];
      auto c = cells.find(r);
      if (c == cells.end()) return false;
      const Cell cell{s.cells[i].x, s.cells[i].y};
      if (s.commitments[i] != kNoTask) {
        auto k = tasks.find(s.commitments[i]);
        if (k == tasks.end()) return false;
        k->second.arrived.insert(r);
      } else if (cell == c->second) {
        departed[r].insert(departed[r].begin(), cell);
      } else {
        departed[r].push_back(cell);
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
  if (rebuilt.taskDigest() != m.task_digest || rebuilt.stateDigest() != m.belief_digest)
    return false;
  state = rebuilt;
  assignment = commitments;
  return true;
}

}  // namespace dtpp
