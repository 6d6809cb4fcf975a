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
  // The common checks, with their standard messages.
  void positive(const std::string& key, double* out) {
    number(
        key, out, [](double v) { return v > 0.0; }, "must be > 0");
  }
  void nonNegative(const std::string& key, double* out) {
    number(
        key, out, [](double v) { return v >= 0.0; }, "must be >= 0");
  }
  void finite(const std::string& key, double* out) {
    number(
        key, out, [](double v) { return std::isfinite(v); }, "must be finite");
  }
  void integerIn(const std::string& key, int* out, int lo, int hi) {
    integer(
        key, out, [=](int v) { return v >= lo && v <= hi; },
        ("must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]").c_str());
  }
  void integerAtLeast(const std::string& key, int* out, int lo) {
    integer(
        key, out, [=](int v) { return v >= lo; }, ("must be >= " + std::to_string(lo)).c_str());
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

void parseSegwayModel(Section s, SegwayParams& p) {
  s.positive("m_b", &p.m_b);
  s.positive("m_w", &p.m_w);
  s.positive("J_w", &p.J_w);
  s.finite("a2", &p.a2);
  s.number("c2", &p.c2, kPositive, "must be > 0 (CoM above the axle)");
  s.positive("A2", &p.A2);
  s.positive("B2", &p.B2);
  s.positive("C2", &p.C2);
  s.positive("K", &p.K);
  s.positive("r", &p.r);
  s.positive("L", &p.L);
  s.positive("g", &p.g);
  s.positive("friction_eps", &p.friction_eps);
  s.nonNegative("friction_coulomb", &p.friction_coulomb);
  s.nonNegative("friction_viscous", &p.friction_viscous);
  s.finish();
}

void parseSegwayBody(Section s, SegwayBodyParams& b, double wheel_radius,
                     const std::string& source) {
  s.positive("wheel_diameter_inertia", &b.wheel_diameter_inertia);
  s.positive("hull_depth", &b.hull_depth);
  s.positive("hull_width", &b.hull_width);
  s.nonNegative("hull_bottom", &b.hull_bottom);
  s.positive("hull_top", &b.hull_top);
  s.positive("head_radius", &b.head_radius);
  s.positive("motor_input_limit", &b.motor_input_limit);
  s.nonNegative("wheel_friction", &b.wheel_friction);
  s.positive("fall_pitch", &b.fall_pitch);
  s.finish();
  if (b.hull_bottom >= wheel_radius) {
    throw InputError(source, "body.hull_bottom", std::to_string(b.hull_bottom),
                     "must be below the wheel radius (the hull would touch the ground)");
  }
}

// The QP back ends and the balance fallback (sub-sections of mpc), in file order.
void parseMpcSolvers(Section& s, SegwayMpcParams& m) {
  Section qp = s.sub("qp");
  qp.integerAtLeast("max_iterations", &m.qp.max_iterations, 1);
  qp.positive("tolerance", &m.qp.tolerance);
  qp.number("max_cpu_time", &m.qp.max_cpu_time, kNonNegative, "must be >= 0 (0 = off)");
  qp.boolean("warm_start", &m.qp.warm_start);
  qp.boolean("mehrotra", &m.qp.mehrotra);
  qp.finish();
  Section slsqp = s.sub("slsqp");
  slsqp.integerAtLeast("max_rounds", &m.slsqp.max_rounds, 1);
  slsqp.integerAtLeast("max_evaluations", &m.slsqp.max_evaluations, 2);
  slsqp.positive("tolerance", &m.slsqp.tolerance);
  slsqp.positive("feasibility", &m.slsqp.feasibility);
  slsqp.finish();
  Section balance = s.sub("balance");
  std::array<double, 5> q{};
  for (int i = 0; i < 5; ++i) q[i] = m.balance.Q[i];
  balance.array("Q", &q, kNonNegative, "must be >= 0");
  for (int i = 0; i < 5; ++i) m.balance.Q[i] = q[i];
  balance.positive("R", &m.balance.R);
  balance.finish();
}

void parseSegwayMpc(Section s, SegwayMpcParams& m, const std::string& source) {
  s.integerIn("horizon", &m.horizon, 2, 400);
  s.positive("dt", &m.dt);
  s.positive("input_limit", &m.input_limit);
  s.array("Q", &m.Q, kNonNegative, "must be >= 0");
  s.array("Qf", &m.Qf, kNonNegative, "must be >= 0");
  s.array("R", &m.R, kPositive, "must be > 0 (the QP must stay strictly convex in u)");
  s.nonNegative("Q_rate", &m.Q_rate);
  s.nonNegative("Q_diff", &m.Q_diff);
  s.array("state_bounds", &m.state_bounds, kPositive, "must be > 0");
  s.nonNegative("box_tightening", &m.box_tightening);
  s.array("bound_tightening", &m.bound_tightening, kNonNegative, "must be >= 0");
  s.boolean("shrink_terminal_horizon", &m.shrink_terminal_horizon);
  s.number("box_penalty_l1", &m.box_penalty_l1, kNonNegative, "must be >= 0 (0 = hard boxes)");
  s.nonNegative("box_penalty_l2", &m.box_penalty_l2);
  s.integerAtLeast("min_terminal_horizon", &m.min_terminal_horizon, 1);
  const int backend = s.choice("qp_solver", {"slsqp", "ipopt"});
  if (backend >= 0) m.backend = backend == 0 ? MpcQpBackend::kSlsqp : MpcQpBackend::kIpopt;
  s.integerIn("sqp_iterations", &m.sqp_iterations, 1, 20);
  s.integerAtLeast("fallback_plan_steps", &m.fallback_plan_steps, 0);
  parseMpcSolvers(s, m);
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

}  // namespace

SegwayConfig parseSegwayConfig(const std::string& yaml_text, const std::string& source) {
  SegwayConfig c;
  Section root(parseText(yaml_text, source), source, "");
  parseSegwayModel(root.sub("model"), c.model);
  parseSegwayBody(root.sub("body"), c.body, c.model.r, source);
  parseSegwayMpc(root.sub("mpc"), c.mpc, source);
  root.finish();
  return c;
}

TurtlebotConfig parseTurtlebotConfig(const std::string& yaml_text, const std::string& source) {
  TurtlebotConfig c;
  Section root(parseText(yaml_text, source), source, "");
  {
    Section s = root.sub("platform");
    TurtlebotParams& p = c.platform;
    s.positive("wheel_radius", &p.wheel_radius);
    s.positive("wheel_separation", &p.wheel_separation);
    s.positive("mass", &p.mass);
    s.positive("wheel_mass", &p.wheel_mass);
    s.positive("base_length", &p.base_length);
    s.positive("base_width", &p.base_width);
    s.positive("base_height", &p.base_height);
    s.positive("ground_clearance", &p.ground_clearance);
    s.positive("caster_offset", &p.caster_offset);
    s.nonNegative("caster_gap", &p.caster_gap);
    s.finite("com_offset", &p.com_offset);
    s.positive("max_linear_speed", &p.max_linear_speed);
    s.positive("max_angular_speed", &p.max_angular_speed);
    s.boolean("limit_wheel_rim_speed", &p.limit_wheel_rim_speed);
    s.positive("wheel_max_torque", &p.wheel_max_torque);
    s.nonNegative("wheel_friction", &p.wheel_friction);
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
    s.positive("control_period", &p.control_period);
    s.nonNegative("kp_heading", &p.kp_heading);
    s.nonNegative("ki_heading", &p.ki_heading);
    s.nonNegative("kd_heading", &p.kd_heading);
    s.nonNegative("kp_distance", &p.kp_distance);
    s.nonNegative("ki_distance", &p.ki_distance);
    s.nonNegative("kd_distance", &p.kd_distance);
    s.nonNegative("integral_limit", &p.integral_limit);
    s.number(
        "heading_gate", &p.heading_gate, [](double v) { return v > 0.0 && v < M_PI; },
        "must be in (0, pi)");
    s.positive("arrive_tolerance", &p.arrive_tolerance);
    s.nonNegative("target_margin", &p.target_margin);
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
