# Segway (Ninebot Elite "cyberpod") for the dtpp physics simulator (dtpp_sim, docs/simulator.md).
# Every field is optional (missing = the default shown here); unknown fields and bad values are
# errors naming this file and the field. Units: SI (m, kg, s, rad, N m).

# Reduced 7-state model x = (X, Y, theta, v, theta_dot, psi, psi_dot): the MPC's prediction model
# and the ODE bodies' physical parameters (robot_models.md section 1.3, the authors' numbers).
model:
  m_b: 44.798                 # body mass [kg]
  m_w: 2.485                  # one wheel [kg]
  J_w: 0.055936595310797      # wheel spin inertia [kg m^2]
  a2: -0.02322718759275       # body CoM forward offset from the axle, body frame [m]
  c2: 0.166845864363019       # body CoM height above the axle, body frame [m]
  A2: 3.604960049044268       # body inertia about body x at the CoM [kg m^2]
  B2: 3.836289730154863       # about body y (pitch) [kg m^2]
  C2: 1.069672194414735       # about body z (yaw) [kg m^2]
  K: 1.261650363363571        # motor torque per unit command [N m]
  r: 0.195                    # wheel radius [m]
  L: 0.5                      # track width [m]
  g: 9.81                     # [m/s^2]
  friction_eps: 0.001         # tanh smoothing width [m/s]
  friction_coulomb: 0.0       # c_C [N m] (segway_sim simulates viscous friction only)
  friction_viscous: 1.225479467549329  # c_V [N m s/m]

# How the robot is built in ODE.
body:
  wheel_diameter_inertia: 0.005  # wheel inertia about a diameter [kg m^2] (neglected by the model)
  hull_depth: 0.39            # collision hull (robots and obstacles) along the heading [m]
  hull_width: 0.6             # across the heading [m]
  hull_bottom: 0.16           # extent below the axle [m] (< r)
  hull_top: 1.0               # extent above the axle [m]
  head_radius: 0.1            # sphere on top of the hull that lands on the ground in a fall [m]
  motor_input_limit: 20.0     # simulator saturation |u_i| (segway_sim umax)
  wheel_friction: 1.0         # wheel-ground Coulomb coefficient
  fall_pitch: 0.7             # |psi - psi_eq| above this [rad] = fallen

# MPC (paper eq. (MPC); robot_models.md section 2, segway_sim tuning).
mpc:
  horizon: 40                 # N
  dt: 0.05                    # control period = prediction step [s] (20 Hz)
  input_limit: 15.0           # U = [-15, 15]^2
  Q:  [0.1, 0.1, 0.0, 0.0, 10.0, 1.0, 10.0]      # (X, Y, theta, v, theta_dot, psi-psi_eq, psi_dot)
  Qf: [100.0, 100.0, 0.0, 1.0, 100.0, 100.0, 200.0]
  R: [0.1, 0.1]
  Q_rate: 0.1                 # ||u_k - u_{k-1}||^2
  Q_diff: 1.0                 # (u_1 - u_2)^2
  state_bounds: [5.0, 31.416, 0.5, 31.416]   # |v|, |theta_dot|, |psi - psi_eq| (reference: 6.2832), |psi_dot|
  box_tightening: 0.02        # C and C_f shrunk by this for k >= 1 [m]
  bound_tightening: [0.1, 0.3, 0.1, 0.3]
  shrink_terminal_horizon: true   # N_term decreases by one per step after a new command
  min_terminal_horizon: 2
  box_penalty_l1: 10000.0     # soft position boxes (exact penalty); 0 and 0 = hard boxes
  box_penalty_l2: 10000.0
  qp_solver: slsqp            # slsqp: condensed QP, NLopt SLSQP + working-set screening; ipopt: sparse QP
  sqp_iterations: 1           # 1 = real-time iteration about the shifted previous plan
  fallback_plan_steps: 10     # failed solve: shifted previous plan for up to this many steps
  slsqp:                      # qp_solver: slsqp
    max_rounds: 12            # screening rounds (one SLSQP run each) before the solve fails
    max_evaluations: 30       # SLSQP evaluations per round (deterministic bound on the solve)
    tolerance: 1.0e-10        # relative tolerance on objective and point
    feasibility: 1.0e-6       # a row off by more than this is violated
  qp:                         # qp_solver: ipopt
    max_iterations: 100       # Ipopt iterations per QP (deterministic bound on the solve)
    tolerance: 1.0e-6
    max_cpu_time: 0.0         # wall-clock cap [s]; 0 = off (keeps runs deterministic)
    warm_start: true
    mehrotra: true
  balance:                    # LQR balance law, the last fallback
    Q: [1.0, 1.0, 1.0, 100.0, 10.0]   # (distance along heading, v, theta_dot, psi-psi_eq, psi_dot)
    R: 1.0
