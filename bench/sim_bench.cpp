// Benchmark of the physics simulator (issue 7):
//  1. Segway MPC step time (wall and thread CPU; median and 99th percentile) against the horizon
//     N, in closed loop with the reduced model along a route of moves;
//  2. real-time factor (simulated seconds per wall second) of PhysicsWorld with 3 and 10 robots,
//     Segways (MPC) and turtlebots (PID), each robot driving back and forth along its own row.
// Targets (issue 7): MPC median < 5 ms at 20 Hz; simulator >= 10x real time for 3 robots.
// Run: bench_sim [--sim-seconds 20] [--route-legs 16] [--backends slsqp ipopt]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "dtpp/sim/physics_world.hpp"
#include "dtpp/sim/segway_mpc.hpp"

using namespace dtpp;
using M = SegwayModel;
using bench::quantile;
using bench::threadCpuSeconds;

namespace {

// Snake route through a 4 x 4 block (adjacent moves only: straight runs and turns), walked
// back and forth.
std::vector<Cell> route(int legs) {
  std::vector<Cell> snake;
  for (int y = 0; y < 4; ++y) {
    for (int i = 0; i < 4; ++i) snake.push_back({y % 2 == 0 ? i : 3 - i, y});
  }
  std::vector<Cell> r = {snake[0]};
  int idx = 0, dir = 1;
  while (static_cast<int>(r.size()) <= legs) {
    if (idx + dir < 0 || idx + dir >= static_cast<int>(snake.size())) dir = -dir;
    idx += dir;
    r.push_back(snake[idx]);
  }
  return r;
}

void benchMpc(MpcQpBackend backend, int horizon, int legs) {
  const M model;
  SegwayMpcParams p;
  p.backend = backend;
  p.horizon = horizon;
  p.min_terminal_horizon = std::min(p.min_terminal_horizon, horizon);
  SegwayMpc mpc(model, p);
  M::State x = M::State::Zero();
  x << 0.5, 0.5, 0.0, 0.0, 0.0, model.equilibriumPitch(), 0.0;
  const std::vector<Cell> path = route(legs);
  std::vector<double> wall, cpu;
  long solved = 0, fallback = 0, iterations = 0;
  double violation = 0.0;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const RobotCommand cmd = RobotCommand::forMove(
        path[i], path[i + 1], cellCentre(path[i + 1], 1.0), 1.0, static_cast<long>(i));
    mpc.setCommand(cmd);
    for (int k = 0; k < 60; ++k) {  // at most 3 s per leg
      const auto w0 = std::chrono::steady_clock::now();
      const double c0 = threadCpuSeconds();
      const MpcStepResult r = mpc.step(x);
      cpu.push_back(threadCpuSeconds() - c0);
      wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
      (r.status == MpcStatus::kSolved ? solved : fallback)++;
      iterations += r.qp_iterations;
      for (int j = 0; j < 50; ++j) {
        x = model.rk4Step(x, r.u, 0.001);
        violation = std::max(violation, cmd.state_box.violation(x.head<2>()));
      }
      if (cmd.terminal_box.contains(x.head<2>())) break;
    }
  }
  std::printf("| %s | %3d | %5zu | %6.2f | %6.2f | %6.2f | %6.2f | %5.2f | %ld | %.3f |\n",
              mpcQpBackendName(backend), horizon, wall.size(), 1e3 * quantile(wall, 0.5),
              1e3 * quantile(wall, 0.99), 1e3 * quantile(cpu, 0.5), 1e3 * quantile(cpu, 0.99),
              static_cast<double>(iterations) / wall.size(), fallback, violation);
}

void benchWorld(RobotKind kind, MpcQpBackend backend, int robots, double sim_seconds) {
  GridDescription g;
  g.width = 10;
  g.height = robots;
  SegwayConfig segway;
  segway.mpc.backend = backend;
  PhysicsWorld w(g, PhysicsWorldParams(), segway, TurtlebotConfig());
  std::vector<int> x(robots, 0), dir(robots, 1);
  for (int i = 0; i < robots; ++i) {
    w.addRobot(kind, i, {0, i});
    w.setCommand(i, RobotCommand::forMove({0, i}, {1, i}, cellCentre({1, i}, 1.0), 1.0, 0));
  }
  long seq = 1, moves = 0;
  const long steps = std::lround(sim_seconds / w.dt());
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = threadCpuSeconds();
  for (long s = 0; s < steps; ++s) {
    w.step();
    if (s % 10 != 0) continue;  // check arrivals at 100 Hz like a step monitor would
    for (int i = 0; i < robots; ++i) {
      if (!w.robotState(i).in_terminal_box) continue;
      const int nx = x[i] + dir[i];
      x[i] = nx;
      if (nx == 9 || nx == 0) dir[i] = -dir[i];
      const Cell cur{x[i], i}, next{x[i] + dir[i], i};
      w.setCommand(i, RobotCommand::forMove(cur, next, cellCentre(next, 1.0), 1.0, seq++));
      ++moves;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const double cpu = threadCpuSeconds() - c0;
  double mpc = 0.0, viol = 0.0;
  for (int i = 0; i < robots; ++i) {
    mpc += w.robotStats(i).mpc_total_solve_seconds;
    viol = std::max(viol, w.robotStats(i).max_state_box_violation);
  }
  std::printf("| %-9s | %s | %2d | %5.1f | %7.2f | %6.2f | %6.2f | %6.2f | %4ld | %ld | %.3f |\n",
              kind == RobotKind::kSegway ? "Segway" : "turtlebot",
              kind == RobotKind::kSegway ? mpcQpBackendName(backend) : "-", robots, sim_seconds,
              wall, sim_seconds / wall, sim_seconds / cpu, sim_seconds / std::max(1e-9, wall - mpc),
              moves,
              w.contactOnsetCount(ContactKind::kRobotRobot) +
                  w.contactOnsetCount(ContactKind::kRobotObstacle),
              viol);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dtpp physics simulator benchmark"};
  double sim_seconds = 20.0;
  int legs = 16;
  std::vector<int> horizons = {10, 20, 30, 40, 60};
  app.add_option("--sim-seconds", sim_seconds, "Simulated time per real-time-factor run [s]")
      ->check(CLI::PositiveNumber);
  app.add_option("--route-legs", legs, "Moves per MPC timing run")->check(CLI::PositiveNumber);
  app.add_option("--horizons", horizons, "MPC horizons to time")->check(CLI::Range(2, 400));
  std::vector<std::string> backend_names = {"slsqp", "ipopt"};
  app.add_option("--backends", backend_names, "MPC QP back ends to compare, in this order")
      ->check(CLI::IsMember({"slsqp", "ipopt"}));
  CLI11_PARSE(app, argc, argv);
  std::vector<MpcQpBackend> backends;
  for (const std::string& b : backend_names)
    backends.push_back(b == "slsqp" ? MpcQpBackend::kSlsqp : MpcQpBackend::kIpopt);

  std::printf("## MPC step time vs horizon (20 Hz, reduced-model plant, %d moves)\n\n", legs);
  std::printf(
      "| QP | N | steps | wall median ms | wall p99 ms | CPU median ms | CPU p99 ms | "
      "solver it/step | fallbacks | max C violation m |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : horizons) {
    for (MpcQpBackend b : backends) benchMpc(b, n, legs);  // side by side, same load
  }

  std::printf("\n## Simulator real-time factor (physics dt 1 ms, dWorldStep)\n\n");
  std::printf(
      "| robots | QP | n | sim s | wall s | RTF wall | RTF CPU | RTF excl. MPC | moves | "
      "contacts | max C violation m |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : {3, 10}) benchWorld(RobotKind::kTurtlebot, MpcQpBackend::kSlsqp, n, sim_seconds);
  for (int n : {3, 10}) {
    for (MpcQpBackend b : backends) benchWorld(RobotKind::kSegway, b, n, sim_seconds);
  }
  return 0;
}
