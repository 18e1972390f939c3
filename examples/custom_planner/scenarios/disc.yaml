name: disc
description: A disc on the straight line to the goal; the straight planner stops before it, swbfo goes round.
bounds: [-30, -30, 30, 30]
goal: [20, 0]
obstacles:
  - {type: circle, center: [0, 0], radius: 3}
robots:
  - {name: r1, start: [-20, 0]}
sim: {max_time: 60}
