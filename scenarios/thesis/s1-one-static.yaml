name: s1-one-static
description: >
  Thesis scenario 1: one static circular obstacle just off the straight line from start to goal.
bounds: [-100, -100, 100, 100]
goal: [-20, 90]
obstacles:
  - {type: circle, center: [0, 50], radius: 8}
robots:
  - {name: r1, start: [50, -90]}
# The thesis's robot keeps 0.5 m from obstacles (the margin of round 1, one radius), and
# swbfo's memory maps at 0.5 m: the values the thesis claims were measured with
# (tests/planning/thesis_claims_test.cpp). The defaults, 0.4 radius and half a radius, follow any
# robot (docs/defaults.md).
planner: {name: swbfo, margin: 0.5, map_resolution: 0.5}
