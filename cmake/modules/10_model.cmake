# Core model: MOMDP, grid world, beliefs, scenarios, policy synthesis, expected pure reward.
find_package(PNG REQUIRED)  # map_server maps in PNG
find_package(Threads REQUIRED)  # factored PBVI threads
dtpp_library(NAME dtpp_model DIR src/core/model DEPS Eigen3::Eigen yaml-cpp PNG::PNG Threads::Threads)
dtpp_gtests(DIR test/core/model LIBS dtpp_model)
dtpp_tool(NAME dtpp_policy SOURCE src/tools/dtpp_policy_main.cpp
          LIBS dtpp_model CLI11::CLI11 nlohmann_json::nlohmann_json)
dtpp_bench(NAME bench_policy SOURCE bench/policy_bench.cpp LIBS dtpp_model)
# The scaling bench runs the closed loop and the in-process team too (dtpp_loop, dtpp_runtime:
# defined by 70_loop and 80_runtime, resolved later).
if(NOT DTPP_MODULES OR ("70_loop" IN_LIST DTPP_MODULES AND "80_runtime" IN_LIST DTPP_MODULES))
  dtpp_bench(NAME bench_scaling SOURCE bench/scaling_bench.cpp
             LIBS dtpp_runtime dtpp_loop CLI11::CLI11 nlohmann_json::nlohmann_json)
endif()
