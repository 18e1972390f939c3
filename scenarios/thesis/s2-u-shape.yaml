name: s2-u-shape
description: Thesis scenario 2 with a U-shaped wall, open towards the robot, across its way to the goal.
bounds: [-100, -100, 100, 100]
goal: [-20, 90]
obstacles:
  - {type: wall, points: [[0, 20], [0, 50], [50, 50], [50, 20]], thickness: 1.0}
robots:
  - {name: r1, start: [50, -90]}
# The thesis's robot keeps 0.5 m from obstacles (the margin of round 1, one radius), and
# swbfo's memory maps at 0.5 m: the values the thesis claims were measured with
# (tests/planning/thesis_claims_test.cpp). The defaults, 0.4 radius and half a radius, follow any
# robot (docs/defaults.md).
planner: {name: swbfo, margin: 0.5, map_resolution: 0.5}
