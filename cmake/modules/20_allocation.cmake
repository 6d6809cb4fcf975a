# Task allocation: factor graph, max-sum nodes and driver, bounded max-sum, exact and greedy
# reference solvers, JSON instances (nlohmann_json is header-only).
dtpp_library(NAME dtpp_allocation DIR src/core/allocation
             DEPS dtpp_model nlohmann_json::nlohmann_json)
dtpp_gtests(DIR test/core/allocation LIBS dtpp_allocation)
dtpp_tool(NAME dtpp_allocate SOURCE src/tools/dtpp_allocate_main.cpp
          LIBS dtpp_allocation CLI11::CLI11 nlohmann_json::nlohmann_json)
dtpp_bench(NAME bench_allocation SOURCE bench/allocation_bench.cpp LIBS dtpp_allocation)
# The CLI test runs the tool itself.
if(TARGET dtpp_allocate_cli_test AND TARGET dtpp_allocate)
  add_dependencies(dtpp_allocate_cli_test dtpp_allocate)
  target_compile_definitions(dtpp_allocate_cli_test PRIVATE
                             DTPP_ALLOCATE_EXE="$<TARGET_FILE:dtpp_allocate>")
endif()
