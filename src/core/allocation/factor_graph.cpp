#include "dtpp/core/allocation/factor_graph.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "dtpp/core/error.hpp"

namespace dtpp {

double tieBreakPreference(int agent_rank, int num_agents, int task_rank, int num_tasks,
                          double epsilon) {
  const double a = static_cast<double>(agent_rank) / std::max(num_agents, 1);
  const double k = static_cast<double>(task_rank) / std::max(num_tasks, 1);
  return -epsilon * (1.0 + k + a - k * a);
}

FactorGraph::FactorGraph(const AllocationProblem& problem) : problem_(problem) {
  validateProblem(problem_, "allocation problem");
  sortProblem(problem_);
  tables_.reserve(problem_.tasks.size());
  for (const AllocationTask& task : problem_.tasks) tables_.push_back(FactorTable::fromTask(task));
  index();
}

FactorGraph::FactorGraph(const AllocationProblem& problem, std::vector<FactorTable> tables)
    : problem_(problem), tables_(std::move(tables)) {
  validateProblem(problem_, "allocation problem");
  sortProblem(problem_);
  if (tables_.size() != problem_.tasks.size())
    throw std::invalid_argument("FactorGraph: one table per task needed");
  for (size_t k = 0; k < tables_.size(); ++k) {
    std::vector<AgentId> ids;
    for (const AllocationCandidate& c : problem_.tasks[k].candidates) ids.push_back(c.agent);
    if (ids != tables_[k].candidates())
      throw std::invalid_argument("FactorGraph: table of task " +
                                  std::to_string(problem_.tasks[k].id) +
                                  " does not match its candidates");
  }
  index();
}

void FactorGraph::index() {
  candidates_.assign(problem_.tasks.size(), {});
  memberships_.assign(problem_.agents.size(), {});
  num_edges_ = 0;
  for (size_t k = 0; k < problem_.tasks.size(); ++k) {
    const auto& candidates = problem_.tasks[k].candidates;
    for (size_t bit = 0; bit < candidates.size(); ++bit) {
      const int a = agentIndex(candidates[bit].agent);
      candidates_[k].push_back(a);
      memberships_[a].push_back(Membership{static_cast<int>(k), static_cast<int>(bit)});
      ++num_edges_;
    }
  }
}

int FactorGraph::agentIndex(AgentId id) const {
  auto it = std::lower_bound(problem_.agents.begin(), problem_.agents.end(), id);
  if (it == problem_.agents.end() || *it != id) return -1;
  return static_cast<int>(it - problem_.agents.begin());
}

int FactorGraph::taskIndex(TaskId id) const {
  auto it = std::lower_bound(problem_.tasks.begin(), problem_.tasks.end(), id,
                             [](const AllocationTask& t, TaskId v) { return t.id < v; });
  if (it == problem_.tasks.end() || it->id != id) return -1;
  return static_cast<int>(it - problem_.tasks.begin());
}

bool FactorGraph::isAcyclic() const {
  return dtpp::isAcyclic(problem_);
}

double FactorGraph::value(const Choice& choice) const {
  if (choice.size() != problem_.agents.size())
    throw std::invalid_argument("FactorGraph::value: one choice per agent needed");
  std::vector<std::uint32_t> masks(tables_.size(), 0);
  for (size_t a = 0; a < choice.size(); ++a) {
    if (choice[a] < 0) continue;
    bool found = false;
    for (const Membership& m : memberships_[a])
      if (m.task == choice[a]) {
        masks[m.task] |= 1u << m.bit;
        found = true;
      }
    if (!found)  // the choice may come from peers' decisions (issue 13)
      throw ProtocolViolation("FactorGraph::value: agent " + std::to_string(problem_.agents[a]) +
                              " is not a candidate of the chosen task");
  }
  double total = 0.0;
  for (size_t k = 0; k < tables_.size(); ++k) total += tables_[k].value(masks[k]);
  return total;
}

Assignment FactorGraph::toAssignment(const Choice& choice) const {
  Assignment out;
  for (size_t a = 0; a < problem_.agents.size(); ++a) {
    std::optional<TaskId> task;
    if (a < choice.size() && choice[a] >= 0) task = problem_.tasks[choice[a]].id;
    out.emplace(problem_.agents[a], task);
  }
  return out;
}

VariableNode FactorGraph::makeVariableNode(int a, double damping, double tie_break_epsilon) const {
  std::vector<VariableOption> options;
  for (const Membership& m : memberships_[a])
    options.push_back(
        VariableOption{problem_.tasks[m.task].id,
                       tieBreakPreference(a, numAgents(), m.task, numTasks(), tie_break_epsilon)});
  return VariableNode(problem_.agents[a], std::move(options), damping);
}

FactorNode FactorGraph::makeFactorNode(int k, double damping) const {
  return FactorNode(problem_.tasks[k].id, tables_[k], damping);
}

}  // namespace dtpp
