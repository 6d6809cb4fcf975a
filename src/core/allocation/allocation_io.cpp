#include "dtpp/core/allocation/allocation_io.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "dtpp/core/error.hpp"
#include "dtpp/core/input_limits.hpp"
#include "dtpp/core/json_input.hpp"

namespace dtpp {

namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& field, const json& value,
                         const std::string& what) const {
    throw InputError(source_, field,
                     value.is_null() ? std::string("missing") : jsonValueText(value), what);
  }

  void onlyKeys(const json& object, const std::string& field,
                const std::set<std::string>& allowed) const {
    for (auto it = object.begin(); it != object.end(); ++it)
      if (!allowed.count(it.key()))
        throw InputError(source_, field.empty() ? it.key() : field + "." + it.key(),
                         jsonValueText(it.value()), "unknown field");
  }

  const json& member(const json& object, const std::string& field, const std::string& key,
                     bool required = true) const {
    static const json null_value;
    const std::string name = field.empty() ? key : field + "." + key;
    auto it = object.find(key);
    if (it == object.end()) {
      if (required) fail(name, null_value, "required field is missing");
      return null_value;
    }
    return *it;
  }

  int integer(const json& value, const std::string& field) const {
    if (!value.is_number_integer()) fail(field, value, "must be an integer");
    // 18446744073709551615 is an unsigned JSON integer: get<int64_t> would read it as -1.
    if (value.is_number_unsigned() &&
        value.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
      fail(field, value, "integer out of range");
    const auto v = value.get<std::int64_t>();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
      fail(field, value, "integer out of range");
    return static_cast<int>(v);
  }

  double number(const json& value, const std::string& field) const {
    if (!value.is_number()) fail(field, value, "must be a number");
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail(field, value, "must be finite");
    return v;
  }

  const json& array(const json& value, const std::string& field,
                    size_t max_size = std::numeric_limits<int>::max()) const {
    if (!value.is_array()) fail(field, value, "must be an array");
    if (value.size() > max_size)
      fail(field, value, "more than the limit of " + std::to_string(max_size) + " entries");
    return value;
  }

 private:
  std::string source_;
};

std::string indexed(const std::string& field, size_t i) {
  return field + "[" + std::to_string(i) + "]";
}

}  // namespace

AllocationProblem parseAllocationInstance(const std::string& json_text, const std::string& source) {
  const json doc = parseJsonBounded(json_text, source);
  const Reader in(source);
  if (!doc.is_object()) in.fail("(document)", doc, "must be a JSON object");
  in.onlyKeys(doc, "", {"agents", "tasks"});

  AllocationProblem problem;
  const json& agents = in.array(in.member(doc, "", "agents"), "agents", limits::kAllocationAgents);
  for (size_t i = 0; i < agents.size(); ++i)
    problem.agents.push_back(in.integer(agents[i], indexed("agents", i)));

  const json& tasks = in.array(in.member(doc, "", "tasks"), "tasks", limits::kAllocationTasks);
  for (size_t k = 0; k < tasks.size(); ++k) {
    const std::string field = indexed("tasks", k);
    const json& t = tasks[k];
    if (!t.is_object()) in.fail(field, t, "must be an object");
    in.onlyKeys(t, field, {"id", "reward", "arrived", "candidates"});
    AllocationTask task;
    const json& id = in.member(t, field, "id");
    task.id = in.integer(id, field + ".id");
    if (task.id == std::numeric_limits<std::int32_t>::min())
      in.fail(field + ".id", id, "reserved: the team wire's 'no task' value");
    const json& reward =
        in.array(in.member(t, field, "reward"), field + ".reward", limits::kRewardLength);
    for (size_t n = 0; n < reward.size(); ++n)
      task.reward.push_back(in.number(reward[n], indexed(field + ".reward", n)));
    const json& arrived = in.member(t, field, "arrived", false);
    if (!arrived.is_null()) {
      in.array(arrived, field + ".arrived", limits::kAllocationAgents);
      for (size_t j = 0; j < arrived.size(); ++j)
        task.arrived.push_back(in.integer(arrived[j], indexed(field + ".arrived", j)));
    }
    const json& candidates = in.array(in.member(t, field, "candidates"), field + ".candidates",
                                      limits::kAllocationAgents);
    for (size_t j = 0; j < candidates.size(); ++j) {
      const std::string cfield = indexed(field + ".candidates", j);
      const json& c = candidates[j];
      if (!c.is_object()) in.fail(cfield, c, "must be an object");
      in.onlyKeys(c, cfield, {"agent", "reach_probability", "expected_cost"});
      AllocationCandidate candidate;
      candidate.agent = in.integer(in.member(c, cfield, "agent"), cfield + ".agent");
      candidate.reach_probability =
          in.number(in.member(c, cfield, "reach_probability"), cfield + ".reach_probability");
      const json& cost_value = in.member(c, cfield, "expected_cost");
      const double cost = in.number(cost_value, cfield + ".expected_cost");
      if (cost < 0.0) in.fail(cfield + ".expected_cost", cost_value, "must be >= 0");
      candidate.value_cost = -cost;
      task.candidates.push_back(candidate);
    }
    problem.tasks.push_back(std::move(task));
  }
  validateProblem(problem, source);
  sortProblem(problem);
  return problem;
}

AllocationProblem loadAllocationInstance(const std::string& path) {
  return parseAllocationInstance(
      readInputFile(path, limits::kInstanceFileBytes, "allocation instance"), path);
}

std::string writeAllocationInstance(const AllocationProblem& problem) {
  nlohmann::ordered_json doc;
  doc["agents"] = problem.agents;
  doc["tasks"] = nlohmann::ordered_json::array();
  for (const AllocationTask& task : problem.tasks) {
    nlohmann::ordered_json t;
    t["id"] = task.id;
    t["reward"] = task.reward;
    t["arrived"] = task.arrived;
    t["candidates"] = nlohmann::ordered_json::array();
    for (const AllocationCandidate& c : task.candidates)
      t["candidates"].push_back(
          nlohmann::ordered_json{{"agent", c.agent},
                                 {"reach_probability", c.reach_probability},
                                 {"expected_cost", c.value_cost == 0.0 ? 0.0 : -c.value_cost}});
    doc["tasks"].push_back(t);
  }
  return doc.dump(2);
}

std::string allocationResultToJson(const AllocationProblem& problem, const AllocationResult& result,
                                   const std::string& solver) {
  nlohmann::ordered_json doc;
  doc["solver"] = solver;
  nlohmann::ordered_json assignment = nlohmann::ordered_json::object();
  for (AgentId agent : problem.agents) {
    auto it = result.assignment.find(agent);
    const std::string key = std::to_string(agent);
    if (it != result.assignment.end() && it->second)
      assignment[key] = *it->second;
    else
      assignment[key] = nullptr;
  }
  doc["assignment"] = assignment;
  doc["objective"] = result.objective;
  doc["iterations"] = result.iterations;
  doc["converged"] = result.converged();
  doc["status"] = toString(result.status);
  if (result.upper_bound) doc["upper_bound"] = *result.upper_bound;
  return doc.dump();
}

}  // namespace dtpp
