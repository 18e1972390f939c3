name: depot-fleet
description: >
  Eight robots cross the Nav2 depot (30 m x 15 m at 0.05 m a cell, ROS map_server map), four
  from each end, between its pillars and shelving. The bounds are the map's own extent. Planner
  parameters are the defaults.
obstacles:
  - {type: grid, file: ../../../shared/data/maps/depot.yaml}
robot: {radius: 0.25, wheel_base: 0.4}
robots:
  - {name: a, start: [1.5, 2.0], goal: [28.5, 12.5]}
  - {name: b, start: [1.5, 5.5], goal: [28.5, 9.0]}
  - {name: c, start: [1.5, 9.0], goal: [28.5, 5.5]}
  - {name: d, start: [1.5, 12.5], goal: [28.5, 2.0]}
  - {name: e, start: [28.5, 3.5], goal: [3.5, 11.0]}
  - {name: f, start: [28.5, 7.5], goal: [3.5, 7.5]}
  - {name: g, start: [28.5, 10.5], goal: [3.5, 3.5]}
  - {name: h, start: [28.5, 14.0], goal: [3.5, 13.5]}
