name: turtlebot
grid:
  - "....."
  - ".U.u."
  - "....."
  - "..U.."
  - "....."
agents:
  - {id: 1, start: [0, 0], kind: turtlebot}
  - {id: 2, start: [4, 4], kind: turtlebot}
task_generator: {tasks_alive: 2, horizon: [5, 9], reward: [0, 10, 18]}
