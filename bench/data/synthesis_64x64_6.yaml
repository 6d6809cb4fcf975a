name: synthesis_64x64_6
description: >
  One task on the shipped 64x64 random map (20 % obstacles, 6 uncertain cells: the shipped 4 and two on the way), tf = 64, for timing one policy synthesis with dtpp_policy (bench/compare_old_new.sh synthesis).
cell_size: 1
map: {file: ../../scenarios/maps/random-64-64-20.map, format: movingai}
uncertain:
  - {cell: [0, 14], prior: 0.5, truth: free}
  - {cell: [4, 48], prior: 0.5, truth: blocked}
  - {cell: [29, 23], prior: 0.5, truth: free}
  - {cell: [49, 25], prior: 0.5, truth: blocked}
  - {cell: [20, 20], prior: 0.5, truth: free}
  - {cell: [30, 28], prior: 0.5, truth: blocked}
agents:
  - {id: 1, start: [9, 8]}
tasks:
  - {id: 1, goal: [[40, 36]], t0: 0, tf: 64, reward: [0, 10]}
