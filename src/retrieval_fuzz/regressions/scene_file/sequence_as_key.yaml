name: default_small
cabinet:
  depth: 0.636
  width: 0.95
  height: 0.4
objects:
  - {name: chips_can_0, class: chips_can, shape: cylinder, radius: 0.037, height: 0.25, x: 0.063, y: 0.327, yaw: 0.847}
  - {name: potted_meat_can_1, [0.1, 0.05, 0.08], x: 0.239, y: -0.252, yaw: 0.333}
