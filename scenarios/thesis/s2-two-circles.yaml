name: s2-two-circles
description: >
  Thesis scenario 2: two discs close together across the way. The 6 m gap between them is wide
  enough for the body, but their summed Gaussian costs make it a local minimum for BFO.
bounds: [-100, -110, 100, 110]
goal: [-20, 100]
obstacles:
  - {type: circle, center: [10, 50], radius: 7}
  - {type: circle, center: [-10, 50], radius: 7}
robots:
  - {name: r1, start: [50, -100]}
# The thesis's robot keeps 0.5 m from obstacles (the margin of round 1, one radius), and
# swbfo's memory maps at 0.5 m: the values the thesis claims were measured with
# (tests/planning/thesis_claims_test.cpp). The defaults, 0.4 radius and half a radius, follow any
# robot (docs/defaults.md).
planner: {name: swbfo, margin: 0.5, map_resolution: 0.5}
