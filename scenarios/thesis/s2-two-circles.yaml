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
# The thesis's W_o (an obstacle's Gaussian falls to 1/e at 3.5 m), the 0.5 m margin of round 1
# and swbfo's memory map at 0.5 m: the values the thesis claims were measured with
# (tests/planning/thesis_claims_test.cpp). The defaults for this robot, 0.32 /m^2, 0.2 m and
# 0.25 m, follow any robot's size (docs/defaults.md); BARN's clutter of small posts needs the
# narrower Gaussian.
planner: {name: swbfo, w_obstacle: 0.08, margin: 0.5, map_resolution: 0.5}
