name: warehouse_50_robots
description: >
  50 robots in a 161x63 Kiva-style warehouse (the size of MovingAI warehouse-10-20-10-2-1, layout from scripts/make_maps.py), 4 uncertain aisle cells, 20 live tasks.
cell_size: 1
map: {file: maps/warehouse-161x63.map, format: movingai}
uncertain:
  - {cell: [22, 9], prior: 0.5, truth: free}
  - {cell: [33, 13], prior: 0.5, truth: blocked}
  - {cell: [72, 0], prior: 0.5, truth: free}
  - {cell: [77, 49], prior: 0.5, truth: blocked}
agents:
  - {id: 1, start: [10, 23]}
  - {id: 2, start: [9, 26]}
  - {id: 3, start: [13, 48]}
  - {id: 4, start: [8, 22]}
  - {id: 5, start: [12, 6]}
  - {id: 6, start: [4, 49]}
  - {id: 7, start: [13, 44]}
  - {id: 8, start: [4, 18]}
  - {id: 9, start: [10, 36]}
  - {id: 10, start: [13, 9]}
  - {id: 11, start: [12, 52]}
  - {id: 12, start: [13, 50]}
  - {id: 13, start: [8, 0]}
  - {id: 14, start: [13, 6]}
  - {id: 15, start: [11, 51]}
  - {id: 16, start: [9, 24]}
  - {id: 17, start: [1, 60]}
  - {id: 18, start: [9, 37]}
  - {id: 19, start: [12, 11]}
  - {id: 20, start: [10, 45]}
  - {id: 21, start: [4, 30]}
  - {id: 22, start: [12, 0]}
  - {id: 23, start: [6, 26]}
  - {id: 24, start: [8, 47]}
  - {id: 25, start: [7, 16]}
  - {id: 26, start: [149, 37]}
  - {id: 27, start: [154, 4]}
  - {id: 28, start: [153, 34]}
  - {id: 29, start: [156, 29]}
  - {id: 30, start: [154, 47]}
  - {id: 31, start: [156, 39]}
  - {id: 32, start: [157, 5]}
  - {id: 33, start: [160, 61]}
  - {id: 34, start: [159, 55]}
  - {id: 35, start: [150, 14]}
  - {id: 36, start: [155, 9]}
  - {id: 37, start: [148, 61]}
  - {id: 38, start: [158, 58]}
  - {id: 39, start: [147, 3]}
  - {id: 40, start: [149, 15]}
  - {id: 41, start: [152, 33]}
  - {id: 42, start: [151, 13]}
  - {id: 43, start: [156, 37]}
  - {id: 44, start: [152, 58]}
  - {id: 45, start: [156, 46]}
  - {id: 46, start: [150, 21]}
  - {id: 47, start: [154, 35]}
  - {id: 48, start: [160, 33]}
  - {id: 49, start: [153, 35]}
  - {id: 50, start: [147, 14]}
task_generator: {tasks_alive: 20, horizon: [40, 80], reward: [0, 10, 18], seed: 5}
