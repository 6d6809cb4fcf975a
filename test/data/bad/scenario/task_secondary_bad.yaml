name: bad_case
cell_size: 1.0
grid:
  - "......."
  - ".#.u.#."
  - "...#..."
  - ".#.U.#."
  - "......."
uncertain:
  - {cell: [3, 3], prior: 0.3}
  - {cell: [3, 1], prior: 0.8}
agents:
  - {id: 1, start: [0, 4], kind: segway}
  - {id: 2, start: [0, 0], kind: turtlebot}
tasks:
  - {id: 7, goal: [[6, 2]], t0: 0, tf: 8, reward: [0, 50, 50], secondary: fast}
