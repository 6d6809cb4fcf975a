# Running totals of the physics simulator (/dtpp/contact_summary, latched): published at start,
# whenever a contact onset occurs and whenever a planning step completes.
std_msgs/Header header          # stamp: simulated time; frame_id: map
uint32 robot_robot              # robot-robot contact onsets since start
uint32 robot_obstacle           # robot-obstacle contact onsets since start
uint32 robot_ground             # robot-ground contact onsets (falls) since start
int32 steps_completed           # planning steps whose observations were published
int32 late_steps                # of those, steps published after ~arrival_timeout without every robot in C_f
float64 sim_time                # simulated time since start, seconds
float64 wall_time               # wall time since start, seconds
float64 physics_wall_time       # wall time spent advancing the physics (controllers included), seconds
float64 physics_real_time_factor  # sim_time / physics_wall_time (0 before the first physics step)
float64 physics_cpu_time        # CPU time of the simulation thread while advancing the physics, seconds
float64 mpc_wall_time           # wall time inside the Segway MPCs (part of physics_wall_time), seconds
float64 max_state_box_violation # largest distance of any axle midpoint outside its state box C, metres
float64 max_step_sim_time       # longest time from a step's start to every robot being in C_f, seconds
int32[] robot_ids               # per robot, in increasing id order:
float64[] state_box_violation   #   largest distance outside C, metres
bool[] fallen                   #   the robot has fallen (Segway pitch beyond body.fall_pitch) at some time
uint32[] mpc_fallbacks          #   Segway MPC steps that applied a fallback (shifted plan or balance law)
