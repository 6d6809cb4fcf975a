# One contact onset seen by the physics simulator (/dtpp/contacts): a pair of things that started
# touching in this physics step (it was not in contact in the step before).
uint8 ROBOT_ROBOT=0             # two robots touch (any parts)
uint8 ROBOT_OBSTACLE=1          # a robot touches a wall, a known obstacle or a blocked uncertain cell
uint8 ROBOT_GROUND=2            # a robot part other than wheels and casters touches the ground (a fall)
std_msgs/Header header          # stamp: simulated time of the physics step; frame_id: map
uint8 kind                      # ROBOT_ROBOT, ROBOT_OBSTACLE or ROBOT_GROUND
int32 robot_a                   # robot id (the lower id for ROBOT_ROBOT)
int32 robot_b                   # the other robot's id for ROBOT_ROBOT, -1 otherwise
dtpp/GridCell obstacle_cell     # the obstacle's cell for ROBOT_OBSTACLE; (-1, -1) = border wall or none
bool uncertain_cell             # the obstacle is an uncertain cell (blocked at that time)
geometry_msgs/Point position    # one contact point, metres, map frame
float64 depth                   # deepest penetration of the pair in this physics step, metres
int32 step                      # planning step being executed (while holding: the last completed one, -1 before step 0)
