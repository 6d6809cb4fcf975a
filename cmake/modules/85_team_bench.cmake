# Decentralized team benchmark (issue 6, "What it must show"): wall time of one planning step
# for 2, 4 and 8 robot processes over LCM, max-sum bytes per step and the LCM round trip beside
# it. Run inside launch_scripts/netns_run.sh; scenarios in bench/data/.
dtpp_bench(NAME bench_team SOURCE bench/team_bench.cpp LIBS dtpp_runtime CLI11::CLI11)
if(TARGET bench_team)
  target_compile_definitions(bench_team PRIVATE DTPP_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/bench/data")
endif()
