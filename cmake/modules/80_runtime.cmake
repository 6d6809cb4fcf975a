# Decentralized runtime (ROS-free): per-robot protocol over a TeamTransport, distributed max-sum,
# the step-synchronous kinematic world.
dtpp_library(NAME dtpp_runtime DIR src/runtime DEPS dtpp_loop dtpp_comm)
dtpp_gtests(DIR test/runtime LIBS dtpp_runtime)
