name: pocket-trio
description: >
  Three robots, one goal, a U-shaped pocket open towards them: r1 meets it first and leaves
  virtual obstacles in it, r2 follows on its line and r3 comes from the side. Small and short,
  for the DDS tests (tests/dds/dds_test.cpp).
bounds: [-30, -30, 30, 30]
goal: [0, 26]
obstacles:
  - {type: wall, points: [[-8, 2], [-8, 14], [8, 14], [8, 2]], thickness: 1.0}
robots:
  - {name: r1, start: [0, -4]}
  - {name: r2, start: [0, -16]}
  - {name: r3, start: [-12, -18]}
planner: {name: swbfo, w_obstacle: 0.08, margin: 0.5, map_resolution: 0.5}
sim: {max_time: 120}
