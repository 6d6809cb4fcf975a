# Local path planning: adjacency partition and forward-DP conflict resolution (paper Section IV).
dtpp_library(NAME dtpp_local DIR src/core/local DEPS dtpp_model)
dtpp_gtests(DIR test/core/local LIBS dtpp_local)
dtpp_bench(NAME bench_local_resolution SOURCE bench/local_resolution_bench.cpp
           LIBS dtpp_local CLI11::CLI11)
