# TurtleBot for the dtpp physics simulator (dtpp_sim, docs/simulator.md). Defaults: TurtleBot3
# Burger (robot_models.md section 3.1). For a TurtleBot2 (Kobuki) use wheel_radius 0.035,
# wheel_separation 0.23, mass 6.3, max_linear_speed 0.7, max_angular_speed 3.14 (1.92 for good
# gyro odometry), limit_wheel_rim_speed false, base 0.35 x 0.35 x 0.4.
# Every field is optional; unknown fields and bad values are errors naming this file and field.

platform:
  wheel_radius: 0.033         # r [m]
  wheel_separation: 0.160     # b [m]
  mass: 1.0                   # total [kg]
  wheel_mass: 0.0285          # one wheel [kg]
  base_length: 0.138          # footprint along the heading [m]
  base_width: 0.178           # across [m]
  base_height: 0.192          # [m]
  ground_clearance: 0.010     # gap under the base; also the caster radius [m]
  caster_offset: 0.05         # casters at +- this along the heading [m]
  caster_gap: 0.001           # front caster's gap above the ground [m]
  com_offset: -0.01           # CoM along the heading from the axle [m]
  max_linear_speed: 0.22      # [m/s]
  max_angular_speed: 2.84     # [rad/s]
  limit_wheel_rim_speed: true # |v| + |omega| b/2 <= max_linear_speed
  wheel_max_torque: 1.0       # hinge motor torque limit [N m]
  wheel_friction: 1.0         # wheel-ground Coulomb coefficient

# PID waypoint controller (robot_models.md section 3.3).
pid:
  control_period: 0.05        # [s] (20 Hz); a multiple of the physics step
  kp_heading: 4.0
  ki_heading: 0.0
  kd_heading: 0.05
  kp_distance: 1.5
  ki_distance: 0.0
  kd_distance: 0.0
  integral_limit: 0.5
  heading_gate: 0.3           # turn in place while |alpha| > this [rad]
  arrive_tolerance: 0.03      # stop within this of the target [m]
  target_margin: 0.15         # target kept this far inside C_f [m]
