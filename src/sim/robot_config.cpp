#include "dtpp/sim/robot_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

// Reads the fields of one YAML mapping, remembering which keys were consumed so that unknown
// keys can be reported by finish().
class Section {
 public:
  Section(const YAML::Node& node, const std::string& file, const std::string& path)
      : node_(node), file_(file), path_(path) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) {
      throw InputError(file_, path_.empty() ? "<root>" : path_, text(node_), "must be a mapping");
    }
  }

  void number(const std::string& key, double* out, const std::function<bool(double)>& ok = nullptr,
              const char* what = "") {
    YAML::Node n = take(key);
    if (!n) return;
    const double v = scalar<double>(n, key);
    if (ok && !ok(v)) throw InputError(file_, full(key), text(n), what);
    *out = v;
  }
  void integer(const std::string& key, int* out, const std::function<bool(int)>& ok = nullptr,
               const char* what = "") {
    YAML::Node n = take(key);
    if (!n) return;
    const int v = scalar<int>(n, key);
    if (ok && !ok(v)) throw InputError(file_, full(key), text(n), what);
    *out = v;
  }
  void boolean(const std::string& key, bool* out) {
    YAML::Node n = take(key);
    if (n) *out = scalar<bool>(n, key);
  }
  // A string that must be one of `choices`; returns the index chosen, or -1 when absent.
  int choice(const std::string& key, const std::vector<std::string>& choices) {
    YAML::Node n = take(key);
    if (!n) return -1;
    const std::string v = scalar<std::string>(n, key);
    for (size_t i = 0; i < choices.size(); ++i) {
      if (v == choices[i]) return static_cast<int>(i);
    }
    std::string all;
    for (const std::string& c : choices) all += (all.empty() ? "" : " or ") + c;
    throw InputError(file_, full(key), text(n), "must be " + all);
  }
  template <size_t N>
  void array(const std::string& key, std::array<double, N>* out,
             const std::function<bool(double)>& ok = nullptr, const char* what = "") {
    YAML::Node n = take(key);
    if (!n) return;
    if (!n.IsSequence() || n.size() != N) {
      throw InputError(file_, full(key), text(n),
                       "must be a list of " + std::to_string(N) + " numbers");
    }
    for (size_t i = 0; i < N; ++i) {
      const double v = scalar<double>(n[i], key + "[" + std::to_string(i) + "]");
      if (ok && !ok(v))
        throw InputError(file_, full(key) + "[" + std::to_string(i) + "]", text(n[i]), what);
      (*out)[i] = v;
    }
  }
  Section sub(const std::string& key) {
    YAML::Node n = take(key);
    return Section(n, file_, full(key));
  }
  void finish() const {
    if (!node_ || node_.IsNull()) return;
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (!used_.count(k)) throw InputError(file_, full(k), text(kv.second), "unknown field");
    }
  }

 private:
  // The value at `key`, or an invalid node (false in a boolean context) when absent.
  YAML::Node take(const std::string& key) {
    used_.insert(key);
    if (!node_ || !node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& map = node_;  // const lookup never inserts
    return map[key];
  }
  template <typename T>
  T scalar(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) throw InputError(file_, full(key), text(n), "must be a scalar");
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      throw InputError(file_, full(key), text(n), "has the wrong type");
    }
  }
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  static std::string text(const YAML::Node& n) {
    std::ostringstream s;
    s << n;
    return s.str();
  }

  YAML::Node node_;
  std::string file_, path_;
  std::set<std::string> used_;
};

const auto kPositive = [](double v) { return v > 0.0; };
const auto kNonNegative = [](double v) { return v >= 0.0; };
const auto kFinite = [](double v) { return std::isfinite(v); };

YAML::Node parseText(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "<root>", "", std::string("invalid YAML: ") + e.what());
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "<file>", path, "cannot open file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

SegwayConfig parseSegwayConfig(const std::string& yaml_text, const std::string& source) {
  SegwayConfig c;
  Section root(parseText(yaml_text, source), source, "");
  {
    Section s = root.sub("model");
    SegwayParams& p = c.model;
    s.number("m_b", &p.m_b, kPositive, "must be > 0");
    s.number("m_w", &p.m_w, kPositive, "must be > 0");
    s.number("J_w", &p.J_w, kPositive, "must be > 0");
    s.number("a2", &p.a2, kFinite, "must be finite");
    s.number("c2", &p.c2, kPositive, "must be > 0 (CoM above the axle)");
    s.number("A2", &p.A2, kPositive, "must be > 0");
    s.number("B2", &p.B2, kPositive, "must be > 0");
    s.number("C2", &p.C2, kPositive, "must be > 0");
    s.number("K", &p.K, kPositive, "must be > 0");
    s.number("r", &p.r, kPositive, "must be > 0");
    s.number("L", &p.L, kPositive, "must be > 0");
    s.number("g", &p.g, kPositive, "must be > 0");
    s.number("friction_eps", &p.friction_eps, kPositive, "must be > 0");
    s.number("friction_coulomb", &p.friction_coulomb, kNonNegative, "must be >= 0");
    s.number("friction_viscous", &p.friction_viscous, kNonNegative, "must be >= 0");
    s.finish();
  }
  {
    Section s = root.sub("body");
    SegwayBodyParams& b = c.body;
    s.number("wheel_diameter_inertia", &b.wheel_diameter_inertia, kPositive, "must be > 0");
    s.number("hull_depth", &b.hull_depth, kPositive, "must be > 0");
    s.number("hull_width", &b.hull_width, kPositive, "must be > 0");
    s.number("hull_bottom", &b.hull_bottom, kNonNegative, "must be >= 0");
    s.number("hull_top", &b.hull_top, kPositive, "must be > 0");
    s.number("head_radius", &b.head_radius, kPositive, "must be > 0");
    s.number("motor_input_limit", &b.motor_input_limit, kPositive, "must be > 0");
    s.number("wheel_friction", &b.wheel_friction, kNonNegative, "must be >= 0");
    s.number("fall_pitch", &b.fall_pitch, kPositive, "must be > 0");
    s.finish();
    if (b.hull_bottom >= c.model.r) {
      throw InputError(source, "body.hull_bottom", std::to_string(b.hull_bottom),
                       "must be below the wheel radius (the hull would touch the ground)");
    }
  }
  {
    Section s = root.sub("mpc");
    SegwayMpcParams& m = c.mpc;
    s.integer(
        "horizon", &m.horizon, [](int v) { return v >= 2 && v <= 400; }, "must be in [2, 400]");
    s.number("dt", &m.dt, kPositive, "must be > 0");
    s.number("input_limit", &m.input_limit, kPositive, "must be > 0");
    s.array("Q", &m.Q, kNonNegative, "must be >= 0");
    s.array("Qf", &m.Qf, kNonNegative, "must be >= 0");
    s.array("R", &m.R, kPositive, "must be > 0 (the QP must stay strictly convex in u)");
    s.number("Q_rate", &m.Q_rate, kNonNegative, "must be >= 0");
    s.number("Q_diff", &m.Q_diff, kNonNegative, "must be >= 0");
    s.array("state_bounds", &m.state_bounds, kPositive, "must be > 0");
    s.number("box_tightening", &m.box_tightening, kNonNegative, "must be >= 0");
    s.array("bound_tightening", &m.bound_tightening, kNonNegative, "must be >= 0");
    s.boolean("shrink_terminal_horizon", &m.shrink_terminal_horizon);
    s.number("box_penalty_l1", &m.box_penalty_l1, kNonNegative, "must be >= 0 (0 = hard boxes)");
    s.number("box_penalty_l2", &m.box_penalty_l2, kNonNegative, "must be >= 0");
    s.integer(
        "min_terminal_horizon", &m.min_terminal_horizon, [](int v) { return v >= 1; },
        "must be >= 1");
    const int backend = s.choice("qp_solver", {"slsqp", "ipopt"});
    if (backend >= 0) m.backend = backend == 0 ? MpcQpBackend::kSlsqp : MpcQpBackend::kIpopt;
    s.integer(
        "sqp_iterations", &m.sqp_iterations, [](int v) { return v >= 1 && v <= 20; },
        "must be in [1, 20]");
    s.integer(
        "fallback_plan_steps", &m.fallback_plan_steps, [](int v) { return v >= 0; },
        "must be >= 0");
    {
      Section q = s.sub("qp");
      q.integer(
          "max_iterations", &m.qp.max_iterations, [](int v) { return v >= 1; }, "must be >= 1");
      q.number("tolerance", &m.qp.tolerance, kPositive, "must be > 0");
      q.number("max_cpu_time", &m.qp.max_cpu_time, kNonNegative, "must be >= 0 (0 = off)");
      q.boolean("warm_start", &m.qp.warm_start);
      q.boolean("mehrotra", &m.qp.mehrotra);
      q.finish();
    }
    {
      Section q = s.sub("slsqp");
      q.integer(
          "max_rounds", &m.slsqp.max_rounds, [](int v) { return v >= 1; }, "must be >= 1");
      q.integer(
          "max_evaluations", &m.slsqp.max_evaluations, [](int v) { return v >= 2; },
          "must be >= 2");
      q.number("tolerance", &m.slsqp.tolerance, kPositive, "must be > 0");
      q.number("feasibility", &m.slsqp.feasibility, kPositive, "must be > 0");
      q.finish();
    }
    {
      Section b = s.sub("balance");
      std::array<double, 5> q{};
      for (int i = 0; i < 5; ++i) q[i] = m.balance.Q[i];
      b.array("Q", &q, kNonNegative, "must be >= 0");
      for (int i = 0; i < 5; ++i) m.balance.Q[i] = q[i];
      b.number("R", &m.balance.R, kPositive, "must be > 0");
      b.finish();
    }
    s.finish();
    if (m.backend == MpcQpBackend::kSlsqp && m.box_penalty_l1 > 0.0 && !(m.box_penalty_l2 > 0.0)) {
      throw InputError(source, "mpc.box_penalty_l2", std::to_string(m.box_penalty_l2),
                       "must be > 0 with soft boxes and qp_solver slsqp");
    }
    if (m.min_terminal_horizon > m.horizon) {
      throw InputError(source, "mpc.min_terminal_horizon", std::to_string(m.min_terminal_horizon),
                       "must not exceed mpc.horizon");
    }
  }
  root.finish();
  return c;
}

TurtlebotConfig parseTurtlebotConfig(const std::string& yaml_text, const std::string& source) {
  TurtlebotConfig c;
  Section root(parseText(yaml_text, source), source, "");
  {
    Section s = root.sub("platform");
    TurtlebotParams& p = c.platform;
    s.number("wheel_radius", &p.wheel_radius, kPositive, "must be > 0");
    s.number("wheel_separation", &p.wheel_separation, kPositive, "must be > 0");
    s.number("mass", &p.mass, kPositive, "must be > 0");
    s.number("wheel_mass", &p.wheel_mass, kPositive, "must be > 0");
    s.number("base_length", &p.base_length, kPositive, "must be > 0");
    s.number("base_width", &p.base_width, kPositive, "must be > 0");
    s.number("base_height", &p.base_height, kPositive, "must be > 0");
    s.number("ground_clearance", &p.ground_clearance, kPositive, "must be > 0");
    s.number("caster_offset", &p.caster_offset, kPositive, "must be > 0");
    s.number("caster_gap", &p.caster_gap, kNonNegative, "must be >= 0");
    s.number("com_offset", &p.com_offset, kFinite, "must be finite");
    s.number("max_linear_speed", &p.max_linear_speed, kPositive, "must be > 0");
    s.number("max_angular_speed", &p.max_angular_speed, kPositive, "must be > 0");
    s.boolean("limit_wheel_rim_speed", &p.limit_wheel_rim_speed);
    s.number("wheel_max_torque", &p.wheel_max_torque, kPositive, "must be > 0");
    s.number("wheel_friction", &p.wheel_friction, kNonNegative, "must be >= 0");
    s.finish();
    if (p.mass <= 2.0 * p.wheel_mass) {
      throw InputError(source, "platform.mass", std::to_string(p.mass),
                       "must exceed the mass of the two wheels");
    }
    if (p.caster_offset >= 0.5 * p.base_length) {
      throw InputError(source, "platform.caster_offset", std::to_string(p.caster_offset),
                       "must be inside the base (< base_length / 2)");
    }
  }
  {
    Section s = root.sub("pid");
    TurtlebotPidParams& p = c.pid;
    s.number("control_period", &p.control_period, kPositive, "must be > 0");
    s.number("kp_heading", &p.kp_heading, kNonNegative, "must be >= 0");
    s.number("ki_heading", &p.ki_heading, kNonNegative, "must be >= 0");
    s.number("kd_heading", &p.kd_heading, kNonNegative, "must be >= 0");
    s.number("kp_distance", &p.kp_distance, kNonNegative, "must be >= 0");
    s.number("ki_distance", &p.ki_distance, kNonNegative, "must be >= 0");
    s.number("kd_distance", &p.kd_distance, kNonNegative, "must be >= 0");
    s.number("integral_limit", &p.integral_limit, kNonNegative, "must be >= 0");
    s.number(
        "heading_gate", &p.heading_gate, [](double v) { return v > 0.0 && v < M_PI; },
        "must be in (0, pi)");
    s.number("arrive_tolerance", &p.arrive_tolerance, kPositive, "must be > 0");
    s.number("target_margin", &p.target_margin, kNonNegative, "must be >= 0");
    s.finish();
  }
  root.finish();
  return c;
}

SegwayConfig loadSegwayConfig(const std::string& path) {
  return parseSegwayConfig(readFile(path), path);
}

TurtlebotConfig loadTurtlebotConfig(const std::string& path) {
  return parseTurtlebotConfig(readFile(path), path);
}

}  // namespace dtpp
