# Render test world in the style of the paper's Fig. 4: three Segways, three uncertain cells,
# a four-cell goal and a short task.
name: three_segways
cell_size: 1.0
grid:
  - ".........."
  - "..##....#."
  - "..u...u..."
  - "......##.."
  - ".#..u....."
  - ".#....##.."
  - ".........."
  - "...##....."
agents:
  - {id: 1, start: [0, 7], kind: segway}
  - {id: 2, start: [9, 0], kind: segway}
  - {id: 3, start: [0, 0], kind: segway}
tasks:
  - {id: 1, goal: [[4, 4], [5, 4], [4, 3], [5, 3]], t0: 0, tf: 12, reward: [0, 40, 60]}
  - {id: 2, goal: [[9, 6]], t0: 0, tf: 5, reward: [0, 30]}
