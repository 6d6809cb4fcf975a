name: bad_case
cell_size: 1.0
grid:
  - "uuuuuuuuuuuu."
  - "............."
agents:
  - {id: 1, start: [0, 0]}
tasks:
  - {id: 7, goal: [[12, 1]], t0: 0, tf: 10, reward: [0, 50, 50]}
model: {max_uncertain_cells: 12}
