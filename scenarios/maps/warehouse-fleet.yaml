name: warehouse-fleet
description: >
  Twenty robots of radius 0.3 m work the aisles of the Nav2 warehouse (30 m x 50 m at 0.03 m a
  cell, ROS map_server map; its unknown cells, the racks' interiors, count as occupied): ten
  leave the staging row for the aisles, ten leave the aisles for the open floor beyond the upper
  racks. The bounds are the map's own extent. Planner parameters are the defaults.
obstacles:
  - {type: grid, file: ../../../shared/data/maps/warehouse.yaml, unknown: occupied}
robot: {radius: 0.3}
robots:
  - {name: in0, start: [-13.0, 2.0], goal: [-12.5, -8.0]}
  - {name: in1, start: [-10.0, 2.0], goal: [-12.5, -14.0]}
  - {name: in2, start: [-6.0, 2.0], goal: [-5.5, -8.0]}
  - {name: in3, start: [-3.0, 2.0], goal: [-5.5, -14.0]}
  - {name: in4, start: [0.0, 2.5], goal: [2.0, -8.0]}
  - {name: in5, start: [3.0, 2.0], goal: [2.0, -14.0]}
  - {name: in6, start: [6.0, 2.0], goal: [9.5, -8.0]}
  - {name: in7, start: [9.0, 2.0], goal: [9.5, -14.0]}
  - {name: in8, start: [12.0, 2.0], goal: [-12.5, -20.0]}
  - {name: in9, start: [14.0, 2.0], goal: [9.5, -20.0]}
  - {name: out0, start: [-12.5, -11.0], goal: [-8.0, 13.0]}
  - {name: out1, start: [-12.5, -17.0], goal: [-3.0, 13.5]}
  - {name: out2, start: [-5.5, -11.0], goal: [0.0, 13.0]}
  - {name: out3, start: [-5.5, -17.0], goal: [4.0, 13.0]}
  - {name: out4, start: [2.0, -11.0], goal: [8.0, 13.0]}
  - {name: out5, start: [2.0, -17.0], goal: [12.0, 13.0]}
  - {name: out6, start: [9.5, -11.0], goal: [12.0, 20.0]}
  - {name: out7, start: [9.5, -17.0], goal: [2.0, 22.0]}
  - {name: out8, start: [2.0, -23.5], goal: [5.0, 22.0]}
  - {name: out9, start: [-5.5, -23.5], goal: [-1.0, 22.0]}
