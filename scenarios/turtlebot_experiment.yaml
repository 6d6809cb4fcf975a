name: turtlebot_experiment
description: >
  The paper's turtlebot experiment: a 5x5 grid with 3 uncertain cells, one truly free ([2, 3])
  and two truly blocked ([1, 1], [3, 1]), each a shortcut through a wall; two turtlebots; a task
  generator keeps 2 tasks alive with random free-cell goals, horizons 5..9 and reward
  (0, 10, 18) (a second arrival is worth 8 more).
cell_size: 0.5
grid:
  - "....."
  - ".#u#."
  - "....."
  - ".U#U."
  - "....."
agents:
  - {id: 1, start: [0, 0], kind: turtlebot}
  - {id: 2, start: [4, 4], kind: turtlebot}
task_generator: {tasks_alive: 2, horizon: [5, 9], reward: [0, 10, 18], seed: 1}
