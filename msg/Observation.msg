# Published by the simulator on /robot_<i>/observation once step `step` has completed for every
# robot (all reached their target boxes): where robot i is now and what it observes.
std_msgs/Header header  # stamp: sim time of completion; frame_id: map
int32 robot_id
int32 step              # the step t whose command led here; the robot is now at s_{t+1}
dtpp/GridCell cell          # s_{t+1}
uint32 observation      # o_{t+1}: bit i set = uncertain cell i observed blocked
bool[] blocked          # the same per uncertain cell (order: increasing y, then x)
