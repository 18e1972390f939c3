name: s2-l-shape
description: Thesis scenario 2 with an L-shaped wall whose corner faces the robot's way to the goal.
bounds: [-100, -100, 100, 100]
goal: [-20, 90]
obstacles:
  - {type: wall, points: [[25, 50], [-10, 50], [-10, 30]], thickness: 1.0}
robots:
  - {name: r1, start: [50, -90]}
# The thesis's W_o (an obstacle's Gaussian falls to 1/e at 3.5 m), the 0.5 m margin of round 1
# and swbfo's memory map at 0.5 m: the values the thesis claims were measured with
# (tests/planning/thesis_claims_test.cpp). The defaults for this robot, 0.32 /m^2, 0.2 m and
# 0.25 m, follow any robot's size (docs/defaults.md); BARN's clutter of small posts needs the
# narrower Gaussian.
planner: {name: swbfo, w_obstacle: 0.08, margin: 0.5, map_resolution: 0.5}
