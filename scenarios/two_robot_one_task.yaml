name: two_robot_one_task
description: >
  Paper Table I / Fig. 2 analogue (7x5, reward (0, 50, 50)). Robot 1's 5-move path along the top
  row crosses the uncertain cell [3, 4] in the wall column x = 3 (prior 0.5, truly free); its
  detour through the gap [3, 0] takes 13 moves, more than tf = 11. Robot 2's 10-move path along
  the bottom row is certain, but with the planning move failure of 0.1 it reaches the goal by
  tf with probability 0.70 only. At t = 0 neither is sure to arrive (V_G = 0.54 and 0.70) and the
  expected pure reward of both (27.8) beats either alone (21.2, 25.3): both commit. At t = 1
  robot 1, next to the cell, sees that it is free (V_G = 1.00) and robot 1 alone (45.6) beats
  both (36.8): robot 2 is released and stays idle.
grid:
  - "...u..."
  - "...#..."
  - "...#..."
  - "...#..."
  - "......."
uncertain:
  - {cell: [3, 4], prior: 0.5}
agents:
  - {id: 1, start: [1, 4]}
  - {id: 2, start: [0, 0]}
tasks:
  - {id: 1, goal: [[6, 4]], t0: 0, tf: 11, reward: [0, 50, 50]}
