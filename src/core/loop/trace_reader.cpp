#include "dtpp/core/loop/trace_reader.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dtpp/core/error.hpp"
#include "dtpp/core/input_limits.hpp"
#include "dtpp/core/json_input.hpp"

namespace dtpp {
namespace {

using nlohmann::json;

// Reads typed fields of one trace line and reports errors as "FILE:LINE", field path, value.
class LineReader {
 public:
  LineReader(const std::string& source, int line) : where_(source + ":" + std::to_string(line)) {}

  [[noreturn]] void fail(const std::string& field, const json& value,
                         const std::string& what) const {
    throw InputError(where_, field, value.is_null() ? "null" : jsonValueText(value), what);
  }
  const json& require(const json& obj, const std::string& key, const std::string& path) const {
    if (!obj.is_object()) fail(path, obj, "must be a JSON object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(join(path, key), json(), "is missing");
    return *it;
  }
  const json* optional(const json& obj, const std::string& key) const {
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }
  int asInt(const json& v, const std::string& field) const {
    if (!v.is_number_integer()) fail(field, v, "must be an integer");
    if (v.is_number_unsigned() && v.get<unsigned long long>() > 1000000000ULL)
      fail(field, v, "is out of range");  // get<long long> would wrap 2^64 - 1 to -1
    const auto x = v.get<long long>();
    if (x < -1000000000LL || x > 1000000000LL) fail(field, v, "is out of range");
    return static_cast<int>(x);
  }
  double asDouble(const json& v, const std::string& field) const {
    if (!v.is_number()) fail(field, v, "must be a number");
    return v.get<double>();
  }
  const json& asArray(const json& v, const std::string& field) const {
    if (!v.is_array()) fail(field, v, "must be a JSON array");
    return v;
  }
  Cell asCell(const json& v, const std::string& field) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer())
      fail(field, v, "must be a cell [x, y] of two integers");
    return {asInt(v[0], field + "[0]"), asInt(v[1], field + "[1]")};
  }
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string at(const std::string& path, size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

 private:
  std::string where_;
};

void parseRobots(const json& j, const LineReader& r, TraceRecord& rec) {
  const json& robots = r.asArray(r.require(j, "robots", ""), "robots");
  for (size_t i = 0; i < robots.size(); ++i) {
    const std::string p = LineReader::at("robots", i);
    const json& o = robots[i];
    TraceRecordRobot rb;
    rb.id = r.asInt(r.require(o, "id", p), p + ".id");
    rb.cell = r.asCell(r.require(o, "cell", p), p + ".cell");
    if (const json* a = r.optional(o, "action"); a && !a->is_null()) {
      if (!a->is_string()) r.fail(p + ".action", *a, "must be a string or null");
      rb.action = a->get<std::string>();
    }
    if (const json* a = r.optional(o, "next_action"); a && !a->is_null()) {
      if (!a->is_string()) r.fail(p + ".next_action", *a, "must be a string or null");
      rb.next_action = a->get<std::string>();
    }
    if (const json* c = r.optional(o, "commitment"); c && !c->is_null())
      rb.commitment = r.asInt(*c, p + ".commitment");
    for (const TraceRecordRobot& other : rec.robots)
      if (other.id == rb.id) r.fail(p + ".id", o["id"], "duplicate robot id");
    rec.robots.push_back(rb);
  }
}

void parseTasks(const json& j, const LineReader& r, TraceRecord& rec) {
  if (const json* tasks = r.optional(j, "tasks")) {
    r.asArray(*tasks, "tasks");
    for (size_t i = 0; i < tasks->size(); ++i) {
      const std::string p = LineReader::at("tasks", i);
      const json& o = (*tasks)[i];
      TraceRecordTask t;
      t.id = r.asInt(r.require(o, "id", p), p + ".id");
      const json& goal = r.asArray(r.require(o, "goal", p), p + ".goal");
      for (size_t g = 0; g < goal.size(); ++g)
        t.goal.push_back(r.asCell(goal[g], LineReader::at(p + ".goal", g)));
      if (const json* v = r.optional(o, "goal_candidates")) {
        r.asArray(*v, p + ".goal_candidates");
        for (size_t k = 0; k < v->size(); ++k) {
          const int c = r.asInt((*v)[k], LineReader::at(p + ".goal_candidates", k));
          if (c < 0) r.fail(LineReader::at(p + ".goal_candidates", k), (*v)[k], "must be >= 0");
          t.goal_candidates.push_back(c);
        }
      }
      if (t.goal.empty() && t.goal_candidates.empty())
        r.fail(p + ".goal", goal, "needs at least one cell (or goal_candidates)");
      if (const json* v = r.optional(o, "t0")) t.t0 = r.asInt(*v, p + ".t0");
      if (const json* v = r.optional(o, "tf")) t.tf = r.asInt(*v, p + ".tf");
      if (const json* v = r.optional(o, "time_left")) {
        t.time_left = r.asInt(*v, p + ".time_left");
      } else if (r.optional(o, "tf")) {
        t.time_left = t.tf - rec.t;
      } else {
        r.fail(p + ".time_left", json(), "is missing (and so is tf)");
      }
      if (const json* v = r.optional(o, "reward")) {
        r.asArray(*v, p + ".reward");
        for (size_t k = 0; k < v->size(); ++k)
          t.reward.push_back(r.asDouble((*v)[k], LineReader::at(p + ".reward", k)));
      }
      if (const json* v = r.optional(o, "expected_pure_reward"); v && !v->is_null())
        t.expected_pure_reward = r.asDouble(*v, p + ".expected_pure_reward");
      if (const json* v = r.optional(o, "arrived")) {
        r.asArray(*v, p + ".arrived");
        for (size_t k = 0; k < v->size(); ++k)
          t.arrived.push_back(r.asInt((*v)[k], LineReader::at(p + ".arrived", k)));
      }
      rec.tasks.push_back(std::move(t));
    }
  }
}

// An optional array of probabilities (goal_belief); absent in older traces.
void parseProbabilities(const json& j, const LineReader& r, const char* key,
                        std::vector<double>& out) {
  const json* v = r.optional(j, key);
  if (!v) return;
  r.asArray(*v, key);
  for (size_t i = 0; i < v->size(); ++i) {
    const double b = r.asDouble((*v)[i], LineReader::at(key, i));
    if (!(b >= -1e-9 && b <= 1.0 + 1e-9))
      r.fail(LineReader::at(key, i), (*v)[i], "must be a probability in [0, 1]");
    out.push_back(std::clamp(b, 0.0, 1.0));
  }
}

TraceRecord parseRecord(const json& j, const LineReader& r, int line) {
  TraceRecord rec;
  rec.line = line;
  if (!j.is_object()) r.fail("(line)", j, "must be a JSON object");
  rec.t = r.asInt(r.require(j, "t", ""), "t");
  if (rec.t < 0) r.fail("t", j["t"], "must be >= 0");

  parseRobots(j, r, rec);
  parseTasks(j, r, rec);

  const json& belief = r.asArray(r.require(j, "belief", ""), "belief");
  for (size_t i = 0; i < belief.size(); ++i) {
    const double b = r.asDouble(belief[i], LineReader::at("belief", i));
    // Sums of doubles may overshoot [0, 1] by rounding; anything further off is an error.
    if (!(b >= -1e-9 && b <= 1.0 + 1e-9))
      r.fail(LineReader::at("belief", i), belief[i], "must be a probability in [0, 1]");
    rec.belief.push_back(std::clamp(b, 0.0, 1.0));
  }
  parseProbabilities(j, r, "goal_belief", rec.goal_belief);
  if (const json* v = r.optional(j, "true_goal")) {
    r.asArray(*v, "true_goal");
    for (size_t i = 0; i < v->size(); ++i) {
      if (!(*v)[i].is_boolean())
        r.fail(LineReader::at("true_goal", i), (*v)[i], "must be true or false");
      rec.true_goal.push_back((*v)[i].get<bool>());
    }
  }
  if (const json* v = r.optional(j, "true_blocked")) {
    r.asArray(*v, "true_blocked");
    for (size_t i = 0; i < v->size(); ++i) {
      if (!(*v)[i].is_boolean())
        r.fail(LineReader::at("true_blocked", i), (*v)[i], "must be true or false");
      rec.true_blocked.push_back((*v)[i].get<bool>());
    }
  }
  if (const json* v = r.optional(j, "rewards_collected")) {
    r.asArray(*v, "rewards_collected");
    for (size_t i = 0; i < v->size(); ++i) {
      const std::string p = LineReader::at("rewards_collected", i);
      TraceRewardCollected c;
      c.task = r.asInt(r.require((*v)[i], "task", p), p + ".task");
      if (const json* a = r.optional((*v)[i], "arrivals"))
        c.arrivals = r.asInt(*a, p + ".arrivals");
      if (const json* a = r.optional((*v)[i], "reward")) c.reward = r.asDouble(*a, p + ".reward");
      rec.rewards_collected.push_back(c);
    }
  }
  if (const json* v = r.optional(j, "collisions")) {
    if (!v->is_object()) r.fail("collisions", *v, "must be a JSON object");
    if (const json* a = r.optional(*v, "vertex"))
      rec.vertex_collisions = r.asInt(*a, "collisions.vertex");
    if (const json* a = r.optional(*v, "swap"))
      rec.swap_collisions = r.asInt(*a, "collisions.swap");
  }
  return rec;
}

}  // namespace

int Trace::indexOf(Time t) const {
  // Records are strictly increasing in t.
  size_t lo = 0, hi = records.size();
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    if (records[mid].t < t)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo < records.size() && records[lo].t == t ? static_cast<int>(lo) : -1;
}

Trace parseTrace(const std::string& jsonl, const std::string& source_name) {
  Trace trace;
  trace.source = source_name;
  std::istringstream in(jsonl);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const LineReader r(source_name, number);
    // Nesting bounded while parsing (a belief nested 200000 deep must not recurse anywhere).
    const json j = parseJsonBounded(line, source_name + ":" + std::to_string(number));
    TraceRecord rec = parseRecord(j, r, number);
    if (!trace.records.empty() && rec.t <= trace.records.back().t)
      r.fail("t", j["t"],
             "must increase from line to line (previous t = " +
                 std::to_string(trace.records.back().t) + ")");
    trace.records.push_back(std::move(rec));
  }
  if (trace.records.empty())
    throw InputError(source_name, "(file)", source_name, "the trace has no records");
  return trace;
}

Trace loadTrace(const std::string& path) {
  return parseTrace(readInputFile(path, limits::kTraceFileBytes, "trace"), path);
}

}  // namespace dtpp
