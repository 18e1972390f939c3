name: s1-one-moving
description: >
  Thesis scenario 1 with a moving obstacle: a disc starting at (-25, 50) and moving +x at 0.3 m/s.
  The robot's straight line crosses y = 50 at x = -4.4 after about 150 m, some 75 s at 2 m/s;
  by then the disc has moved 22 m and its centre is near x = -2.5, right across the robot's way.
bounds: [-100, -100, 100, 100]
goal: [-20, 90]
obstacles:
  - {type: circle, center: [-25, 50], radius: 8, velocity: [0.3, 0]}
robots:
  - {name: r1, start: [50, -90]}
# The thesis's W_o (an obstacle's Gaussian falls to 1/e at 3.5 m), the 0.5 m margin of round 1
# and swbfo's memory map at 0.5 m: the values the thesis claims were measured with
# (tests/planning/thesis_claims_test.cpp). The defaults for this robot, 0.32 /m^2, 0.2 m and
# 0.25 m, follow any robot's size (docs/defaults.md); BARN's clutter of small posts needs the
# narrower Gaussian.
planner: {name: swbfo, w_obstacle: 0.08, margin: 0.5, map_resolution: 0.5}
