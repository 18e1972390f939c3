name: swarm-sharing
description: >
  Six robots, one goal, after the thesis's figures 5.11-5.12. A U-shaped pocket open towards
  the robots lies across the way of r1, r2, r3 and r4: r1 meets it first, r2 follows on the
  same line 50 m behind, r3 and r4 come at it from either side. An L-shaped wall with its
  inner corner facing r5 stands on the left, and a disc in r6's way on the right. With sharing
  on, the robots that come later find r1's virtual obstacles already filling the pocket.
bounds: [-100, -100, 100, 100]
goal: [0, 90]
obstacles:
  - {type: wall, points: [[-15, 20], [-15, 45], [15, 45], [15, 20]], thickness: 1.0}
  - {type: wall, points: [[-55, 35], [-28, 35], [-28, 15]], thickness: 1.0}
  - {type: circle, center: [38, 0], radius: 8}
robots:
  - {name: r1, start: [0, -40]}
  - {name: r2, start: [0, -90]}
  - {name: r3, start: [-35, -90]}
  - {name: r4, start: [35, -90]}
  - {name: r5, start: [-95, -90]}
  - {name: r6, start: [75, -90]}
# The thesis's W_o (an obstacle's Gaussian falls to 1/e at 3.5 m), the 0.5 m margin of round 1
# and swbfo's memory map at 0.5 m: the values the thesis claims were measured with
# (tests/planning/thesis_claims_test.cpp). The defaults for this robot, 0.32 /m^2, 0.2 m and
# 0.25 m, follow any robot's size (docs/defaults.md); BARN's clutter of small posts needs the
# narrower Gaussian.
planner: {name: swbfo, w_obstacle: 0.08, margin: 0.5, map_resolution: 0.5}
