name: bad_case
cell_size: 1.0
grid:
  - "uuuuuuuuuuuuu."
  - ".............."
agents:
  - {id: 1, start: [0, 0]}
tasks:
  - {id: 7, goal: [[13, 1]], t0: 0, tf: 8, reward: [0, 50, 50]}
model: {max_uncertain_cells: 12}
