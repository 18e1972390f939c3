name: s1-three
description: Thesis scenario 1 with three static circular obstacles between start and goal.
bounds: [-100, -110, 100, 110]
goal: [-20, 100]
obstacles:
  - {type: circle, center: [0, -10], radius: 8}
  - {type: circle, center: [0, 30], radius: 8}
  - {type: circle, center: [20, 10], radius: 8}
robots:
  - {name: r1, start: [50, -100]}
# The thesis's robot keeps 0.5 m from obstacles (the margin of round 1, one radius), and
# swbfo's memory maps at 0.5 m: the values the thesis claims were measured with
# (tests/planning/thesis_claims_test.cpp). The defaults, 0.4 radius and half a radius, follow any
# robot (docs/defaults.md).
planner: {name: swbfo, margin: 0.5, map_resolution: 0.5}
