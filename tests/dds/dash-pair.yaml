name: dash-pair
description: Two robots crossing an empty arena side by side, a few seconds each; the realtime DDS test (tests/dds/dds_test.cpp).
bounds: [-10, -10, 10, 10]
obstacles: []
robots:
  - {name: a, start: [-2, -6], goal: [-2, 4]}
  - {name: b, start: [2, -6], goal: [2, 4]}
sim: {max_time: 30}
