name: bad_case
cell_size: 1.0
grid:
  - "uuuuuuu."
  - "........"
agents:
  - {id: 1, start: [0, 0]}
tasks:
  - {id: 7, goal: [[7, 1]], t0: 0, tf: 8, reward: [0, 50, 50]}
