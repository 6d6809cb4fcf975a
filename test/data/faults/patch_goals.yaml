# Task generator with goal patches, candidate sets and scripted tasks: exercises every draw of
# scripts/task_generator.py against the C++ TaskGenerator (task_generator_py_test).
name: patch_goals
grid:
  - "......."
  - ".#u#.#."
  - "......."
  - ".#.U.#."
  - "......."
agents:
  - {id: 1, start: [0, 4]}
  - {id: 4, start: [0, 0]}
  - {id: 7, start: [6, 0]}
tasks:
  - {id: 3, goal: [[3, 2], [4, 2]], t0: 1, tf: 6, reward: [0, 5, 8], candidates: [7, 1]}
  - {id: 9, goal: [[6, 4]], t0: 4, tf: 30, reward: [0, 10, 18]}
task_generator: {tasks_alive: 3, horizon: [2, 11], reward: [0, 4, 9, 11], candidates: [4, 1],
                 goal_size: 3, seed: 12345}
