name: uncertain_goals_team
description: >
  Two robots on the map of scenarios/uncertain_goals.yaml (issue 17): task 1's parcel is on one
  of two shelves, [2, 2] (prior 0.5, truly empty) or [6, 6] (prior 0.5, truly there), seen only
  from the shelf itself; task 2 is a certain goal at [0, 6]. The team test
  (test/ros/uncertain_goals_team.test) runs one planner_node per robot over LCM and checks that
  the team decides exactly what dtpp_run decides: goal-candidate observations travel between the
  robots like obstacle observations, and both robots' beliefs about the shelves stay equal.
grid:
  - "......."
  - ".#.#.#."
  - "......."
  - ".#u#U#."
  - "......."
  - ".#.#.#."
  - "......."
uncertain:
  - {cell: [2, 3], prior: 0.5}
  - {cell: [4, 3], prior: 0.5}
model:
  goal_accuracy_by_distance: [1.0]
  goal_accuracy_beyond: 0.5
agents:
  - {id: 1, start: [0, 0]}
  - {id: 2, start: [6, 0]}
tasks:
  - id: 1
    goal:
      - {cell: [2, 2], prior: 0.5, truth: false}
      - {cell: [6, 6], prior: 0.5, truth: true}
    tf: 30
    reward: [0, 50]
    secondary: time
  - id: 2
    goal: [[0, 6]]
    tf: 30
    reward: [0, 30]
