name: office_map_server
description: >
  Two rooms joined by a door (uncertain) on a map_server map, downsampled to 0.5 m cells.
cell_size: 0.5
map: {file: maps/office-map-server.yaml, format: map_server}
uncertain:
  - {cell: [10, 6], prior: 0.3, truth: free}
agents:
  - {id: 1, start: [2, 2]}
  - {id: 2, start: [3, 8]}
  - {id: 3, start: [16, 3]}
task_generator: {tasks_alive: 2, horizon: [16, 24], reward: [0, 10, 18], seed: 1}
