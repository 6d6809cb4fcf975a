name: dense_8_robots
description: >
  A denser setting for the collision and speed checks: 8 robots on a 10x10 grid with pillars and
  4 uncertain cells (two truly free, two truly blocked); a task generator keeps 4 tasks alive
  with random free-cell goals, horizons 6..12 and reward (0, 10, 18). Robots meet often, so
  local resolution runs most steps; with --no-local-resolution robots collide.
grid:
  - ".........."
  - ".##..u.##."
  - ".........."
  - "..#....#.."
  - "..#.UU.#.."
  - ".........."
  - "..#....#.."
  - ".##.u..##."
  - ".........."
  - ".........."
agents:
  - {id: 1, start: [0, 0]}
  - {id: 2, start: [9, 0]}
  - {id: 3, start: [0, 9]}
  - {id: 4, start: [9, 9]}
  - {id: 5, start: [4, 0]}
  - {id: 6, start: [5, 9]}
  - {id: 7, start: [0, 5]}
  - {id: 8, start: [9, 4]}
task_generator: {tasks_alive: 4, horizon: [6, 12], reward: [0, 10, 18], seed: 1}
