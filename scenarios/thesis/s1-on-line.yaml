name: s1-on-line
description: >
  Thesis scenario 1 with the obstacle exactly on the straight line from start to goal: the
  symmetric case where a potential field balances in front of the disc.
bounds: [-100, -110, 100, 110]
goal: [0, 100]
obstacles:
  - {type: circle, center: [0, -10], radius: 8}
robots:
  - {name: r1, start: [0, -100]}
# The thesis's robot keeps 0.5 m from obstacles (the margin of round 1, one radius), and
# swbfo's memory maps at 0.5 m: the values the thesis claims were measured with
# (tests/planning/thesis_claims_test.cpp). The defaults, 0.4 radius and half a radius, follow any
# robot (docs/defaults.md).
planner: {name: swbfo, margin: 0.5, map_resolution: 0.5}
