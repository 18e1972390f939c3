name: s1-one-static
description: >
  Thesis scenario 1: one static circular obstacle just off the straight line from start to goal.
bounds: [-100, -100, 100, 100]
goal: [-20, 90]
obstacles:
  - {type: circle, center: [0, 50], radius: 8}
robots:
  - {name: r1, start: [50, -90]}
# The thesis's W_o (an obstacle's Gaussian falls to 1/e at 3.5 m), the 0.5 m margin of round 1
# and swbfo's memory map at 0.5 m: the values the thesis claims were measured with
# (tests/planning/thesis_claims_test.cpp). The defaults for this robot, 0.32 /m^2, 0.2 m and
# 0.25 m, follow any robot's size (docs/defaults.md); BARN's clutter of small posts needs the
# narrower Gaussian.
planner: {name: swbfo, w_obstacle: 0.08, margin: 0.5, map_resolution: 0.5}
