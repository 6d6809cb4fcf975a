# The closed loop: world simulation, task set, team planner, traces (ROS-free).
dtpp_library(NAME dtpp_loop DIR src/core/loop
             DEPS dtpp_allocation dtpp_local dtpp_model nlohmann_json::nlohmann_json)
dtpp_gtests(DIR test/core/loop LIBS dtpp_loop)
dtpp_tool(NAME dtpp_run SOURCE src/tools/dtpp_run_main.cpp LIBS dtpp_loop CLI11::CLI11)
dtpp_bench(NAME bench_loop SOURCE bench/loop_bench.cpp LIBS dtpp_loop)
