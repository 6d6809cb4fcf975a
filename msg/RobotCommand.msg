# The command of one planning step from a planner node to its robot (/robot_<i>/command).
std_msgs/Header header  # stamp: when planned; frame_id: map
int32 robot_id
int32 step              # planning step t this command belongs to
string action           # N, S, W, E or IDLE
dtpp/GridCell cell          # current cell s_t
dtpp/GridCell target        # cell the action aims at (= cell for IDLE)
geometry_msgs/Point waypoint   # target cell centre, metres, map frame (z = 0)
dtpp/Box state_box      # C: current cell box union target cell box, metres
dtpp/Box terminal_box   # C_f: target cell box, metres
