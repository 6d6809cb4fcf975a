#include "dtpp/sim/segway_model.hpp"

#include <cmath>

namespace dtpp {

SegwayModel::SegwayModel(const SegwayParams& params) : p_(params) {}

double SegwayModel::equilibriumPitch() const {
  return std::atan2(-p_.a2, p_.c2);
}

double SegwayModel::pitchInertiaAboutAxle() const {
  return p_.B2 + (p_.a2 * p_.a2 + p_.c2 * p_.c2) * p_.m_b;
}

double SegwayModel::rollingInertia() const {
  return 2.0 * p_.J_w + (p_.m_b + 2.0 * p_.m_w) * p_.r * p_.r;
}

double SegwayModel::massDeterminant(double psi) const {
  const double l = p_.c2 * std::cos(psi) - p_.a2 * std::sin(psi);
  return 2.0 * (pitchInertiaAboutAxle() * rollingInertia() - p_.m_b * p_.m_b * p_.r * p_.r * l * l);
}

double SegwayModel::yawDeterminant(double psi) const {
  const double s = std::sin(psi), c = std::cos(psi);
  const double h = p_.a2 * c + p_.c2 * s;
  return p_.L * p_.L * (p_.J_w + p_.m_w * p_.r * p_.r) +
         2.0 * p_.r * p_.r * (p_.C2 * c * c + p_.A2 * s * s + p_.m_b * h * h);
}

double SegwayModel::gainV(double psi) const {
  const double l = p_.c2 * std::cos(psi) - p_.a2 * std::sin(psi);
  return 2.0 * p_.K * p_.r * (pitchInertiaAboutAxle() + p_.m_b * p_.r * l) / massDeterminant(psi);
}

double SegwayModel::gainTheta(double psi) const {
  return p_.K * p_.L * p_.r / yawDeterminant(psi);
}

double SegwayModel::gainPsi(double psi) const {
  const double l = p_.c2 * std::cos(psi) - p_.a2 * std::sin(psi);
  return -2.0 * p_.K * (rollingInertia() + p_.m_b * p_.r * l) / massDeterminant(psi);
}

double SegwayModel::friction(double v, double psi_dot) const {
  const double slip = v - p_.r * psi_dot;
  return p_.friction_coulomb * std::tanh(slip / p_.friction_eps) + p_.friction_viscous * slip;
}

SegwayModel::State SegwayModel::drift(const State& x) const {
  const double theta = x[kTheta], v = x[kV], td = x[kThetaDot], psi = x[kPsi], pd = x[kPsiDot];
  const double s = std::sin(psi), c = std::cos(psi), s2 = std::sin(2.0 * psi);
  const double h = p_.a2 * c + p_.c2 * s;
  const double l = p_.c2 * c - p_.a2 * s;
  const double mb = p_.m_b, r = p_.r, g = p_.g;
  const double IB = pitchInertiaAboutAxle(), Mr = rollingInertia();
  const double D = massDeterminant(psi), Dt = yawDeterminant(psi);
  const double F = friction(v, pd);
  const double dAC = p_.A2 - p_.C2;

  State f;
  f[kX] = v * std::cos(theta);
  f[kY] = v * std::sin(theta);
  f[kTheta] = td;
  f[kV] = r / (2.0 * D) *
          (-8.0 * F * (IB + mb * r * l) + 4.0 * mb * r * IB * h * pd * pd -
           4.0 * g * mb * mb * r * l * h +
           mb * r * td * td * (2.0 * dAC * l * s2 + 4.0 * p_.B2 * h + 4.0 * mb * h * h * h));
  f[kThetaDot] = -r * r * td / Dt * (2.0 * mb * h * v + (4.0 * mb * l * h + dAC * s2) * pd);
  f[kPsi] = pd;
  f[kPsiDot] = (4.0 * F * (Mr + mb * r * l) + 2.0 * g * mb * Mr * h -
                2.0 * mb * mb * r * r * l * h * pd * pd +
                td * td * (4.0 * mb * (p_.J_w + p_.m_w * r * r) * l * h - dAC * Mr * s2)) /
               D;
  return f;
}

SegwayModel::InputMatrix SegwayModel::inputMatrix(const State& x) const {
  const double psi = x[kPsi];
  const double gv = gainV(psi), gt = gainTheta(psi), gp = gainPsi(psi);
  InputMatrix G = InputMatrix::Zero();
  G(kV, 0) = gv;
  G(kV, 1) = gv;
  G(kThetaDot, 0) = -gt;
  G(kThetaDot, 1) = gt;
  G(kPsiDot, 0) = gp;
  G(kPsiDot, 1) = gp;
  return G;
}

SegwayModel::State SegwayModel::derivative(const State& x, const Input& u) const {
  return drift(x) + inputMatrix(x) * u;
}

SegwayModel::State SegwayModel::rk4Step(const State& x, const Input& u, double dt) const {
  const State k1 = derivative(x, u);
  const State k2 = derivative(x + 0.5 * dt * k1, u);
  const State k3 = derivative(x + 0.5 * dt * k2, u);
  const State k4 = derivative(x + dt * k3, u);
  return x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

void SegwayModel::linearize(const State& x_bar, const Input& u_bar, StateMatrix* A, InputMatrix* B,
                            State* c) const {
  // Central differences: the model is smooth (the tanh friction has width eps, so the step is
  // kept well below eps for v and psi_dot when Coulomb friction is on).
  const State f0 = derivative(x_bar, u_bar);
  for (int j = 0; j < kNx; ++j) {
    double step = 1e-6 * std::max(1.0, std::abs(x_bar[j]));
    if (p_.friction_coulomb != 0.0 && (j == kV || j == kPsiDot)) step = 1e-3 * p_.friction_eps;
    State xp = x_bar, xm = x_bar;
    xp[j] += step;
    xm[j] -= step;
    A->col(j) = (derivative(xp, u_bar) - derivative(xm, u_bar)) / (2.0 * step);
  }
  *B = inputMatrix(x_bar);  // exact: the model is affine in u
  *c = f0 - (*A) * x_bar - (*B) * u_bar;
}

}  // namespace dtpp
