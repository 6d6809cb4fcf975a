name: team_bench_4_robots
description: >
  bench_team, 4 robots: a 7x7 grid with pillars and 3 uncertain cells (two truly free, one truly
  blocked); a task generator keeps 3 tasks alive with random free-cell goals, horizons 5..10 and
  reward (0, 10, 18). The robots start in the corners and meet in the middle.
grid:
  - "......."
  - ".#.u.#."
  - "......."
  - ".#.U.#."
  - "......."
  - ".#.u.#."
  - "......."
agents:
  - {id: 1, start: [0, 0]}
  - {id: 2, start: [6, 0]}
  - {id: 3, start: [0, 6]}
  - {id: 4, start: [6, 6]}
task_generator: {tasks_alive: 3, horizon: [5, 10], reward: [0, 10, 18], seed: 4}
