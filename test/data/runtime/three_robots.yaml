name: three_robots_runtime
grid:
  - "......."
  - ".#u#.#."
  - "......."
  - ".#.U.#."
  - "......."
agents:
  - {id: 1, start: [0, 4]}
  - {id: 2, start: [0, 0]}
  - {id: 3, start: [6, 0]}
tasks:
  - {id: 1, goal: [[3, 2]], t0: 0, tf: 9, reward: [0, 5, 8]}
  - {id: 2, goal: [[6, 4]], t0: 2, tf: 12, reward: [0, 10, 18]}
task_generator: {tasks_alive: 2, horizon: [5, 9], reward: [0, 10, 18]}
