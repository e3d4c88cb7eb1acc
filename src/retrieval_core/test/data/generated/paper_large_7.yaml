name: large_7
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.778
  width: 1.003
  height: 0.55
  wall_thickness: 0.03
objects:
  - {name: orange_0, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.636, y: 0.429, yaw: 1.677}
  - {name: gelatin_box_1, class: gelatin_box, shape: box, size: [0.085, 0.03, 0.07], x: 0.35, y: 0.375, yaw: 1.916}
  - {name: sugar_box_2, class: sugar_box, shape: box, size: [0.09, 0.045, 0.175], x: 0.662, y: 0.307, yaw: -0.273}
  - {name: sugar_box_3, class: sugar_box, shape: box, size: [0.09, 0.045, 0.175], x: 0.4, y: 0.17, yaw: -2.951}
  - {name: potted_meat_can_4, class: potted_meat_can, shape: box, size: [0.1, 0.05, 0.08], x: 0.486, y: 0.318, yaw: 1.073, target: true}
  - {name: pudding_box_5, class: pudding_box, shape: box, size: [0.11, 0.035, 0.09], x: 0.41, y: 0.398, yaw: -1.299}
  - {name: chips_can_6, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.55, y: 0.247, yaw: -1.654}
  - {name: soup_can_7, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.482, y: 0.436, yaw: 1.291}
