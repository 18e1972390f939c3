name: open
description: An empty field; any planner that drives at its goal reaches it.
bounds: [-30, -30, 30, 30]
goal: [20, 0]
robots:
  - {name: r1, start: [-20, 0]}
sim: {max_time: 60}
