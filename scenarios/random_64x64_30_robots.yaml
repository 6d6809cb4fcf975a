name: random_64x64_30_robots
description: >
  30 robots on a 64x64 random map (20% obstacles, seed 20, scripts/make_maps.py), 4 uncertain corridor cells, 10 live tasks with horizons 32..64.
cell_size: 1
map: {file: maps/random-64-64-20.map, format: movingai}
uncertain:
  - {cell: [0, 14], prior: 0.5, truth: free}
  - {cell: [4, 48], prior: 0.5, truth: blocked}
  - {cell: [29, 23], prior: 0.5, truth: free}
  - {cell: [49, 25], prior: 0.5, truth: blocked}
agents:
  - {id: 1, start: [55, 55]}
  - {id: 2, start: [0, 63]}
  - {id: 3, start: [37, 17]}
  - {id: 4, start: [61, 51]}
  - {id: 5, start: [10, 19]}
  - {id: 6, start: [50, 55]}
  - {id: 7, start: [16, 33]}
  - {id: 8, start: [5, 13]}
  - {id: 9, start: [25, 61]}
  - {id: 10, start: [9, 57]}
  - {id: 11, start: [26, 46]}
  - {id: 12, start: [7, 13]}
  - {id: 13, start: [14, 32]}
  - {id: 14, start: [46, 51]}
  - {id: 15, start: [47, 12]}
  - {id: 16, start: [4, 42]}
  - {id: 17, start: [56, 35]}
  - {id: 18, start: [14, 14]}
  - {id: 19, start: [19, 33]}
  - {id: 20, start: [4, 24]}
  - {id: 21, start: [37, 53]}
  - {id: 22, start: [63, 54]}
  - {id: 23, start: [11, 23]}
  - {id: 24, start: [24, 25]}
  - {id: 25, start: [36, 24]}
  - {id: 26, start: [52, 24]}
  - {id: 27, start: [57, 38]}
  - {id: 28, start: [28, 56]}
  - {id: 29, start: [21, 51]}
  - {id: 30, start: [54, 55]}
task_generator: {tasks_alive: 10, horizon: [32, 64], reward: [0, 10, 18], seed: 3}
