// The reduced Segway model against the numbers of robot_models.md sections 1.4, 1.5 and 1.7, and
// against independent checks (finite differences, the mass-matrix interpretation of D, energy).
#include "dtpp/sim/segway_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

namespace dtpp {
namespace {

using M = SegwayModel;

M::State upright(const SegwayModel& m) {
  M::State x = M::State::Zero();
  x[M::kPsi] = m.equilibriumPitch();
  return x;
}

TEST(SegwayModel, EquilibriumPitchMatchesReference) {
  SegwayModel m;
  EXPECT_NEAR(m.equilibriumPitch(), 0.138324423615, 1e-11);
  const M::State f = m.drift(upright(m));
  EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-12);  // at rest upright nothing moves
  // Away from psi_eq gravity acts: leaning forward accelerates the pitch forward.
  M::State x = upright(m);
  x[M::kPsi] += 0.05;
  EXPECT_GT(m.drift(x)[M::kPsiDot], 0.0);
}

TEST(SegwayModel, AuxiliaryQuantitiesMatchReference) {
  SegwayModel m;
  const double psi = m.equilibriumPitch();
  EXPECT_NEAR(m.pitchInertiaAboutAxle(), 5.10752, 5e-5);
  EXPECT_NEAR(m.rollingInertia(), 2.00430, 5e-5);
  EXPECT_NEAR(m.massDeterminant(psi), 16.1431, 5e-4);
  EXPECT_NEAR(m.yawDeterminant(psi), 0.122621, 5e-6);
}

TEST(SegwayModel, InputGainsMatchReference) {
  SegwayModel m;
  const double psi = m.equilibriumPitch();
  EXPECT_NEAR(m.gainV(psi), 0.20053, 5e-6);
  EXPECT_NEAR(m.gainTheta(psi), 1.00318, 5e-6);
  EXPECT_NEAR(m.gainPsi(psi), -0.54331, 5e-6);
  const M::InputMatrix G = m.inputMatrix(upright(m));
  EXPECT_DOUBLE_EQ(G(M::kV, 0), G(M::kV, 1));
  EXPECT_DOUBLE_EQ(G(M::kThetaDot, 0), -G(M::kThetaDot, 1));
  EXPECT_DOUBLE_EQ(G(M::kPsiDot, 0), G(M::kPsiDot, 1));
  EXPECT_EQ(
      G.row(M::kX).norm() + G.row(M::kY).norm() + G.row(M::kTheta).norm() + G.row(M::kPsi).norm(),
      0.0);
}

TEST(SegwayModel, DIsTwiceR2TimesTheMassMatrixDeterminant) {
  SegwayModel m;
  const SegwayParams& p = m.params();
  for (double psi : {-0.4, 0.0, 0.138, 0.5}) {
    const double l = p.c2 * std::cos(psi) - p.a2 * std::sin(psi);
    const double M11 = p.m_b + 2 * p.m_w + 2 * p.J_w / (p.r * p.r);
    const double M22 = m.pitchInertiaAboutAxle();
    const double M12 = p.m_b * l;
    EXPECT_NEAR(m.massDeterminant(psi), 2 * p.r * p.r * (M11 * M22 - M12 * M12), 1e-10);
  }
}

TEST(SegwayModel, JacobianAtUprightMatchesReference) {
  SegwayModel m;
  M::StateMatrix A;
  M::InputMatrix B;
  M::State c;
  const M::State x = upright(m);
  m.linearize(x, M::Input::Zero(), &A, &B, &c);
  EXPECT_NEAR(A(M::kV, M::kPsi), -2.6319, 5e-4);
  EXPECT_NEAR(A(M::kPsiDot, M::kPsi), 18.383, 5e-3);
  // With c_V = 1.2255 the v-column is -0.390 and +1.056 (robot_models.md section 1.7 item 4).
  EXPECT_NEAR(A(M::kV, M::kV), -0.390, 5e-3);
  EXPECT_NEAR(A(M::kPsiDot, M::kV), 1.056, 5e-3);
  EXPECT_NEAR(A(M::kX, M::kV), 1.0, 1e-9);
  EXPECT_NEAR(A(M::kTheta, M::kThetaDot), 1.0, 1e-9);
  // The affine term makes the linearization exact at the point.
  EXPECT_LT((A * x + c - m.drift(x)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SegwayModel, LinearizationIsFirstOrderAccurateAwayFromUpright) {
  SegwayModel m;
  M::State x;
  x << 1.0, 2.0, 0.7, 0.8, 0.5, 0.25, -0.3;
  const M::Input u(3.0, -2.0);
  M::StateMatrix A;
  M::InputMatrix B;
  M::State c;
  m.linearize(x, u, &A, &B, &c);
  M::State dx;
  dx << 0.0, 0.0, 1e-4, -2e-4, 1e-4, 3e-4, 2e-4;
  const M::Input du(1e-3, 2e-3);
  const M::State exact = m.derivative(x + dx, u + du);
  const M::State lin = A * (x + dx) + B * (u + du) + c;
  // Second-order remainder: |dx|^2 ~ 1e-7 times curvature.
  EXPECT_LT((exact - lin).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(SegwayModel, YawIsDrivenByTheWheelDifference) {
  SegwayModel m;
  M::State x = upright(m);
  const M::State d = m.derivative(x, M::Input(-1.0, 1.0));  // right wheel forward
  EXPECT_NEAR(d[M::kThetaDot], 2 * 1.00318, 1e-4);
  EXPECT_NEAR(d[M::kV], 0.0, 1e-12);
  EXPECT_NEAR(d[M::kPsiDot], 0.0, 1e-12);
}

TEST(SegwayModel, FrictionFreeModelConservesEnergyAtRestYaw) {
  // With c_V = c_C = 0, u = 0 and theta_dot = 0 the planar model is conservative: the energy
  // 0.5 q_dot' M(psi) q_dot + m_b g l(psi) (q = (s, psi), s_dot = v) stays constant under RK4.
  SegwayParams p;
  p.friction_viscous = 0.0;
  SegwayModel m(p);
  M::State x = upright(m);
  x[M::kPsi] += 0.3;
  x[M::kV] = 0.2;
  auto energy = [&](const M::State& s) {
    const double psi = s[M::kPsi];
    const double l = p.c2 * std::cos(psi) - p.a2 * std::sin(psi);
    const double M11 = p.m_b + 2 * p.m_w + 2 * p.J_w / (p.r * p.r);
    const double M22 = m.pitchInertiaAboutAxle();
    const double M12 = p.m_b * l;
    const double v = s[M::kV], w = s[M::kPsiDot];
    return 0.5 * (M11 * v * v + 2 * M12 * v * w + M22 * w * w) + p.m_b * p.g * l;
  };
  const double e0 = energy(x);
  for (int i = 0; i < 1000; ++i) x = m.rk4Step(x, M::Input::Zero(), 1e-3);
  EXPECT_NEAR(energy(x), e0, 1e-6 * std::abs(e0));
  EXPECT_GT(std::abs(x[M::kPsi] - m.equilibriumPitch()), 0.3);  // it fell further: non-trivial
}

// With yaw motion the total energy adds 0.5 I_yaw(psi) theta_dot^2, I_yaw = D_theta / (2 r^2).
// The reference model conserves it exactly when A2 = C2 (all h, l and wheel terms are then
// consistent with the Lagrangian); with A2 != C2 its (A2 - C2) theta_dot^2 terms do not (a
// property of the reference equations, documented in docs/simulator.md), which this test pins.
TEST(SegwayModel, YawingEnergyIsConservedExactlyWhenA2EqualsC2) {
  auto drift = [](SegwayParams p) {
    p.friction_viscous = 0.0;
    SegwayModel m(p);
    auto energy = [&](const M::State& s) {
      const double psi = s[M::kPsi];
      const double l = p.c2 * std::cos(psi) - p.a2 * std::sin(psi);
      const double M11 = p.m_b + 2 * p.m_w + 2 * p.J_w / (p.r * p.r);
      const double M22 = m.pitchInertiaAboutAxle(), M12 = p.m_b * l;
      const double Iyaw = m.yawDeterminant(psi) / (2 * p.r * p.r);
      const double v = s[M::kV], w = s[M::kPsiDot], td = s[M::kThetaDot];
      return 0.5 * (M11 * v * v + 2 * M12 * v * w + M22 * w * w) + 0.5 * Iyaw * td * td +
             p.m_b * p.g * l;
    };
    M::State x = upright(m);
    x[M::kPsi] += 0.3;
    x[M::kThetaDot] = 2.0;
    x[M::kV] = 0.2;
    const double e0 = energy(x);
    for (int i = 0; i < 1000; ++i) x = m.rk4Step(x, M::Input::Zero(), 1e-3);
    return (energy(x) - e0) / e0;
  };
  SegwayParams same;
  same.A2 = same.C2;
  EXPECT_LT(std::abs(drift(same)), 1e-9);
  EXPECT_GT(std::abs(drift(SegwayParams())), 1e-2);  // the reference terms: 2.8 % in 1 s
}

}  // namespace
}  // namespace dtpp
