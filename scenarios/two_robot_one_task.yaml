name: sanity
grid:
  - "......."
  - ".#.u.#."
  - "......."
  - ".#.U.#."
  - "......."
agents:
  - {id: 1, start: [0, 4]}
  - {id: 2, start: [0, 0]}
tasks:
  - {id: 1, goal: [[6, 2]], t0: 0, tf: 8, reward: [0, 50, 50]}
