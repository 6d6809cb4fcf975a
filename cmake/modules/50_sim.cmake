# Physics simulator (issue 7): ODE world, Segway and turtlebot models, Segway MPC (SQP with NLopt SLSQP
# on the condensed QP, or Ipopt on the sparse QP), turtlebot PID, config loaders. No ROS.
pkg_check_modules(DTPP_ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(DTPP_IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(DTPP_NLOPT REQUIRED IMPORTED_TARGET nlopt)
dtpp_library(NAME dtpp_sim DIR src/sim
             DEPS Eigen3::Eigen yaml-cpp PkgConfig::DTPP_ODE PkgConfig::DTPP_IPOPT PkgConfig::DTPP_NLOPT)
dtpp_gtests(DIR test/sim LIBS dtpp_sim)
dtpp_bench(NAME bench_sim SOURCE bench/sim_bench.cpp LIBS dtpp_sim CLI11::CLI11)
