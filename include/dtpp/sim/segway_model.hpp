#pragma once
// Reduced 7-state model of the Segway (Ninebot Elite "cyberpod"), the prediction model of the
// Segway MPC (paper Section VI, "Segway simulation"): x_dot = f(x) + g1(x) u1 + g2(x) u2.
//
// State order (as in the authors' code, robot_models.md section 1.1; the paper lists the same
// states as [X, Y, theta, theta_dot, v, psi, psi_dot]):
//   x = (X [m], Y [m], theta [rad], v [m/s], theta_dot [rad/s], psi [rad], psi_dot [rad/s])
// with (X, Y) the axle midpoint, theta the heading (yaw, counter-clockwise), v the forward speed,
// psi the body pitch about the axle (positive = top of the body leaning forward).
// Inputs u = (u1 left wheel, u2 right wheel): K u_i is the motor torque [N m] between the body
// and wheel i (positive drives the wheel forward). Equations: robot_models.md section 1.4.

#include <Eigen/Core>

namespace dtpp {

/// Physical parameters of the reduced model (robot_models.md section 1.3). Defaults are the
/// authors' numbers with the viscous friction of their simulator (c_C = 0, c_V = 1.2255).
struct SegwayParams {
  double m_b = 44.798;             ///< Body mass [kg].
  double m_w = 2.485;              ///< Mass of one wheel [kg].
  double J_w = 0.055936595310797;  ///< Spin inertia of one wheel about the axle [kg m^2].
  double a2 = -0.02322718759275;   ///< Body CoM forward offset from the axle, body frame [m].
  double c2 = 0.166845864363019;   ///< Body CoM height above the axle, body frame [m].
  double A2 = 3.604960049044268;   ///< Body inertia about body x (roll) at the CoM [kg m^2].
  double B2 = 3.836289730154863;   ///< Body inertia about body y (pitch) at the CoM [kg m^2].
  double C2 = 1.069672194414735;   ///< Body inertia about body z (yaw) at the CoM [kg m^2].
  double K = 1.261650363363571;    ///< Motor gain: torque per unit command [N m].
  double r = 0.195;                ///< Wheel radius [m].
  double L = 0.5;                  ///< Track width, wheel to wheel [m].
  double g = 9.81;                 ///< Gravity [m/s^2].
  double friction_eps = 1.0e-3;    ///< Smoothing width epsilon of the tanh friction [m/s].
  double friction_coulomb = 0.0;   ///< c_C, tanh friction coefficient [N m].
  double friction_viscous = 1.225479467549329;  ///< c_V, viscous coefficient [N m s/m].
};

class SegwayModel {
 public:
  static constexpr int kNx = 7;
  static constexpr int kNu = 2;
  using State = Eigen::Matrix<double, kNx, 1>;
  using Input = Eigen::Matrix<double, kNu, 1>;
  using StateMatrix = Eigen::Matrix<double, kNx, kNx>;
  using InputMatrix = Eigen::Matrix<double, kNx, kNu>;

  enum Index { kX = 0, kY = 1, kTheta = 2, kV = 3, kThetaDot = 4, kPsi = 5, kPsiDot = 6 };

  explicit SegwayModel(const SegwayParams& params = SegwayParams());
  const SegwayParams& params() const { return p_; }

  /// psi_eq = atan(-a2 / c2): the pitch at which the CoM is above the axle (section 1.5) [rad].
  double equilibriumPitch() const;

  /// Body pitch inertia about the axle, I_B = B2 + (a2^2 + c2^2) m_b [kg m^2].
  double pitchInertiaAboutAxle() const;
  /// M_r = 2 J_w + (m_b + 2 m_w) r^2 [kg m^2].
  double rollingInertia() const;
  /// D(psi) = 2 [I_B M_r - m_b^2 r^2 l(psi)^2].
  double massDeterminant(double psi) const;
  /// D_theta(psi) = L^2 (J_w + m_w r^2) + 2 r^2 (C2 cos^2 + A2 sin^2 + m_b h^2).
  double yawDeterminant(double psi) const;
  /// Input gains of one wheel: v_dot per unit u, theta_dot_dot per unit (u2 - u1),
  /// psi_dot_dot per unit u.
  double gainV(double psi) const;
  double gainTheta(double psi) const;
  double gainPsi(double psi) const;
  /// Friction term F = c_C tanh((v - r psi_dot)/eps) + c_V (v - r psi_dot) [N m]; it acts as a
  /// torque -F on each wheel.
  double friction(double v, double psi_dot) const;

  /// Drift f(x).
  State drift(const State& x) const;
  /// [g1(x) g2(x)].
  InputMatrix inputMatrix(const State& x) const;
  /// f(x) + g1(x) u1 + g2(x) u2.
  State derivative(const State& x, const Input& u) const;
  /// One classical Runge-Kutta 4 step of length dt [s] with u held constant.
  State rk4Step(const State& x, const Input& u, double dt) const;

  /// Continuous-time affine linearization at (x_bar, u_bar):
  /// x_dot ~ A x + B u + c, exact at the point (central differences for A, B = g(x_bar)).
  void linearize(const State& x_bar, const Input& u_bar, StateMatrix* A, InputMatrix* B,
                 State* c) const;

 private:
  SegwayParams p_;
};

}  // namespace dtpp
