name: large_2
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.818
  width: 1.15
  height: 0.55
  wall_thickness: 0.03
objects:
  - {name: mustard_bottle_0, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.755, y: 0.085, yaw: -0.98}
  - {name: chips_can_1, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.678, y: 0.251, yaw: 0.23}
  - {name: pudding_box_2, class: pudding_box, shape: box, size: [0.11, 0.035, 0.09], x: 0.646, y: 0.026, yaw: 2.131}
  - {name: potted_meat_can_3, class: potted_meat_can, shape: box, size: [0.1, 0.05, 0.08], x: 0.381, y: 0.21, yaw: 0.138}
  - {name: soup_can_4, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.384, y: -0.012, yaw: 0.701}
  - {name: soup_can_5, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.62, y: -0.109, yaw: -2.165}
  - {name: sugar_box_6, class: sugar_box, shape: box, size: [0.09, 0.045, 0.175], x: 0.5, y: 0.27, yaw: 0.685}
  - {name: potted_meat_can_7, class: potted_meat_can, shape: box, size: [0.1, 0.05, 0.08], x: 0.442, y: 0.086, yaw: 3.126}
  - {name: banana_8, class: banana, shape: box, size: [0.19, 0.04, 0.04], x: 0.549, y: 0.083, yaw: 1.295, target: true}
