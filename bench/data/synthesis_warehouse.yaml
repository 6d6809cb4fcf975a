name: synthesis_warehouse
description: >
  One task on the shipped warehouse (161x63, 4 uncertain aisle cells), tf = 80, for timing one policy synthesis with dtpp_policy (bench/compare_old_new.sh synthesis).
cell_size: 1
map: {file: ../../scenarios/maps/warehouse-161x63.map, format: movingai}
uncertain:
  - {cell: [22, 9], prior: 0.5, truth: free}
  - {cell: [33, 13], prior: 0.5, truth: blocked}
  - {cell: [72, 0], prior: 0.5, truth: free}
  - {cell: [77, 49], prior: 0.5, truth: blocked}
agents:
  - {id: 1, start: [10, 23]}
tasks:
  - {id: 1, goal: [[80, 30]], t0: 0, tf: 80, reward: [0, 10]}
