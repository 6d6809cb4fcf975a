// One physics step: the robots' controllers at their periods, the Segway motor torques, collision,
// integration, contact onsets and the per-robot statistics.
#include <algorithm>
#include <cmath>

#include "physics_world_impl.hpp"

namespace dtpp {

using namespace ode;  // NOLINT: the ODE helpers of this module

SegwayModel::State PhysicsWorld::Impl::measureSegway(const Robot& r) const {
  using M = SegwayModel;
  const Eigen::Matrix3d R = rotationOf(r.chassis);
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  const Eigen::Vector3d w = vec(dBodyGetAngularVel(r.chassis));
  const Eigen::Vector3d p = axleMidpoint(r), v = axleVelocity(r);
  M::State x;
  x[M::kX] = p.x();
  x[M::kY] = p.y();
  x[M::kTheta] = yaw;
  x[M::kV] = v.x() * std::cos(yaw) + v.y() * std::sin(yaw);
  x[M::kThetaDot] = w.z();
  x[M::kPsi] = pitch;
  x[M::kPsiDot] = -w.x() * std::sin(yaw) + w.y() * std::cos(yaw);
  return x;
}

void PhysicsWorld::Impl::runController(Robot& r) {
  ++r.stats.control_steps;
  if (r.kind == RobotKind::kSegway) {
    const double lim = segway.body.motor_input_limit;
    if (r.override_input) {
      for (int i = 0; i < 2; ++i) r.u[i] = std::clamp(r.override_u[i], -lim, lim);
      return;
    }
    r.last_mpc = r.mpc->step(measureSegway(r));
    for (int i = 0; i < 2; ++i) r.u[i] = std::clamp(r.last_mpc.u[i], -lim, lim);
    RobotStats& s = r.stats;
    if (r.last_mpc.status == MpcStatus::kSolved) ++s.mpc_solved;
    if (r.last_mpc.status == MpcStatus::kShiftedPlan) ++s.mpc_shifted_plan;
    if (r.last_mpc.status == MpcStatus::kBalance) ++s.mpc_balance;
    s.mpc_max_qp_iterations = std::max(s.mpc_max_qp_iterations, r.last_mpc.qp_iterations);
    s.mpc_max_solve_seconds = std::max(s.mpc_max_solve_seconds, r.last_mpc.solve_seconds);
    s.mpc_total_solve_seconds += r.last_mpc.solve_seconds;
  } else {
    const Eigen::Matrix3d R = rotationOf(r.chassis);
    const Eigen::Vector3d p = axleMidpoint(r);
    const Eigen::Vector3d pose(p.x(), p.y(), std::atan2(R(1, 0), R(0, 0)));
    const Eigen::Vector2d vw =
        r.override_twist ? saturateTwist(turtlebot.platform, r.override_vw.x(), r.override_vw.y())
                         : r.pid->step(pose);
    r.wheel_cmd = wheelRatesFromTwist(turtlebot.platform, vw.x(), vw.y());
    dJointSetHingeParam(r.hinge_left, dParamVel, r.wheel_cmd.left);
    dJointSetHingeParam(r.hinge_right, dParamVel, r.wheel_cmd.right);
  }
}

void PhysicsWorld::Impl::applySegwayTorques(Robot& r) {
  // Motor torque K u_i minus the joint friction F of the reduced model, with F computed from
  // the mean wheel spin relative to the body, (v - r psi_dot) / r, exactly as in the model.
  const SegwayParams& p = segway.model;
  const double rel =
      0.5 * (dJointGetHingeAngleRate(r.hinge_left) + dJointGetHingeAngleRate(r.hinge_right));
  const double slip = p.r * rel;
  const double F =
      p.friction_coulomb * std::tanh(slip / p.friction_eps) + p.friction_viscous * slip;
  dJointAddHingeTorque(r.hinge_left, p.K * r.u[0] - F);
  dJointAddHingeTorque(r.hinge_right, p.K * r.u[1] - F);
}

void PhysicsWorld::Impl::step() {
  for (auto& [id, r] : robots) {
    if (steps % r->control_period_steps == 0) runController(*r);
  }
  for (auto& [id, r] : robots) {
    if (r->kind == RobotKind::kSegway) applySegwayTorques(*r);
  }
  step_contacts.clear();
  dSpaceCollide(space.get(), this, &Impl::nearCallback);
  if (params.quick_step) {
    dWorldQuickStep(world.get(), params.dt);
  } else {
    dWorldStep(world.get(), params.dt);
  }
  dJointGroupEmpty(contact_group.get());
  ++steps;

  last_contacts.clear();
  std::map<PairKey, bool> pairs;
  for (auto& [key, c] : step_contacts) {
    c.time = now();
    last_contacts.push_back(c);
    pairs[key] = true;
    if (!previous_pairs.count(key)) {
      onsets.push_back(c);
      ++onset_counts[static_cast<int>(c.kind)];
    }
  }
  previous_pairs.swap(pairs);

  for (auto& [id, r] : robots) {
    const Eigen::Vector2d p = axleMidpoint(*r).head<2>();
    r->stats.max_state_box_violation =
        std::max(r->stats.max_state_box_violation, r->command.state_box.violation(p));
    if (r->kind == RobotKind::kSegway) {
      const double pitch = measureSegway(*r)[SegwayModel::kPsi];
      if (std::abs(pitch - segway_model.equilibriumPitch()) > segway.body.fall_pitch) {
        r->stats.ever_fallen = true;
      }
    }
  }
}

}  // namespace dtpp
