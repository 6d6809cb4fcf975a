name: team_bench_2_robots
description: >
  bench_team, 2 robots: a 5x5 grid with 2 uncertain cells (one truly free, one truly blocked),
  each a shortcut through a wall; a task generator keeps 2 tasks alive with random free-cell
  goals, horizons 5..9 and reward (0, 10, 18).
grid:
  - "....."
  - ".#u#."
  - "....."
  - ".#U#."
  - "....."
agents:
  - {id: 1, start: [0, 0]}
  - {id: 2, start: [4, 4]}
task_generator: {tasks_alive: 2, horizon: [5, 9], reward: [0, 10, 18], seed: 2}
