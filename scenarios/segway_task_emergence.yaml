name: segway_task_emergence
description: >
  The paper's three-Segway task-emergence simulation (Fig. 6). Task 1 (goal [0, 2], tf = 4) can
  only be reached through the uncertain cell [1, 2] (prior 0.2, truly blocked): robot 2 commits
  to it at t = 0 but cannot make its tf. Task 2 appears at t = 1 with a one-cell goal [6, 2] at
  the east end of the corridor y = 2 and reward (0, 20, 36), so a second arrival pays; robots 1
  and 3 commit to it. At t = 2 robot 2, next to [1, 2], sees the cell blocked: task 1 is lost
  (it expires at t = 4 unpaid), robot 2 switches to task 2 and robot 3 turns idle. At t = 5
  robots 1 and 2 are both next to the goal; local resolution lets robot 1 in first and holds
  robot 2, and at t = 6 robot 1 keeps moving (north, out of the goal) to make room; robot 2
  enters at t = 8, one step before tf = 9: two arrivals, 36. Task 3 appears at t = 6 for robot 3.
  (With probability about 0.05 the cell [1, 2] flips to free in the first step, before robot 2
  is within the flip guard; then robot 2 makes task 1.)
cell_size: 1.0
grid:
  - "........."
  - "######.#."
  - ".U......."
  - "########."
  - "........."
uncertain:
  - {cell: [1, 2], prior: 0.2}
agents:
  - {id: 1, start: [7, 0]}
  - {id: 2, start: [4, 2]}
  - {id: 3, start: [2, 4]}
tasks:
  - {id: 1, goal: [[0, 2]], t0: 0, tf: 4, reward: [0, 20, 20]}
  - {id: 2, goal: [[6, 2]], t0: 1, tf: 9, reward: [0, 20, 36]}
  - {id: 3, goal: [[0, 4]], t0: 6, tf: 12, reward: [0, 10, 10]}
