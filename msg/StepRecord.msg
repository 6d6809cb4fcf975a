# What one planner node decided at one step (/dtpp/steps), for monitoring and tests.
std_msgs/Header header
int32 robot_id
int32 step
dtpp/GridCell cell
bool committed          # false: the paper's empty set (idle)
int32 commitment        # task id when committed
string action           # N, S, W, E or IDLE
float64 expected_pure_reward   # sum_k F_k at the team's allocation (reward units)
int32 maxsum_iterations
bool digests_agree      # every robot held the same task set and belief at the barrier
float64 step_seconds    # wall time from barrier to command
