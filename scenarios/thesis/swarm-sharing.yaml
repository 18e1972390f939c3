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
# The thesis's robot keeps 0.5 m from obstacles (the margin of round 1, one radius), and
# swbfo's memory maps at 0.5 m: the values the thesis claims were measured with
# (tests/planning/thesis_claims_test.cpp). The defaults, 0.4 radius and half a radius, follow any
# robot (docs/defaults.md).
planner: {name: swbfo, margin: 0.5, map_resolution: 0.5}
