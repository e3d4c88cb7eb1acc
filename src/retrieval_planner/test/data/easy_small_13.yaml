name: easy_small_13
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.654
  width: 0.866
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: potted_meat_can_0, class: potted_meat_can, shape: box, size: [0.1, 0.05, 0.08], x: 0.188, y: -0.294, yaw: 0.414}
  - {name: chips_can_1, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.054, y: -0.265, yaw: -1.295}
  - {name: soup_can_2, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.158, y: -0.142, yaw: 2.423}
  - {name: chips_can_3, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.071, y: -0.092, yaw: -2.137}
  - {name: potted_meat_can_4, class: potted_meat_can, shape: box, size: [0.1, 0.05, 0.08], x: 0.291, y: 0.038, yaw: 0.618}
  - {name: gelatin_box_5, class: gelatin_box, shape: box, size: [0.085, 0.03, 0.07], x: 0.116, y: 0.288, yaw: -2.703}
  - {name: chips_can_6, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.316, y: -0.277, yaw: 1.744, target: true}
  - {name: mustard_bottle_7, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.163, y: 0.173, yaw: -0.229}
