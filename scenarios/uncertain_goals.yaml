name: uncertain_goals
description: >
  A task whose goal is uncertain (issue 17): a parcel is on one of two shelves, [2, 2] near the
  robot (prior 0.5, truly empty) or [6, 6] across the map (prior 0.5, truly there), and the robot
  sees a shelf only when standing on it (model.goal_accuracy_by_distance [1.0], 0.5 beyond). Two
  uncertain cells in the middle row may block the short ways. Checking the near shelf first costs
  4 + 0.5 * 8 = 8 expected moves against 12 + 0.5 * 8 = 16 the other way round, so the robot goes
  to [2, 2], finds it empty and moves on to [6, 6]; V_G = 1 - 0.25 = 0.75 at t = 0. The task
  counts arrival time (secondary: time): with the default `moves` the robot may wait on the way
  (IDLE is free) and arrives later with the same V_G.
grid:
  - "......."
  - ".#.#.#."
  - "......."
  - ".#u#U#."
  - "......."
  - ".#.#.#."
  - "......."
uncertain:
  - {cell: [2, 3], prior: 0.5}
  - {cell: [4, 3], prior: 0.5}
model:
  goal_accuracy_by_distance: [1.0]
  goal_accuracy_beyond: 0.5
agents:
  - {id: 1, start: [0, 0]}
tasks:
  - id: 1
    goal:
      - {cell: [2, 2], prior: 0.5, truth: false}
      - {cell: [6, 6], prior: 0.5, truth: true}
    tf: 30
    reward: [0, 50]
    secondary: time
