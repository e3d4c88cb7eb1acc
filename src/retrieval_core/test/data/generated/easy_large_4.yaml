name: easy_large_4
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.786
  width: 1.178
  height: 0.55
  wall_thickness: 0.03
objects:
  - {name: mustard_bottle_0, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.084, y: -0.207, yaw: -2.375}
  - {name: chips_can_1, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.043, y: -0.365, yaw: 2.214}
  - {name: chips_can_2, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.226, y: -0.371, yaw: -3.107}
  - {name: orange_3, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.226, y: -0.218, yaw: 1.378, target: true}
  - {name: bleach_cleanser_4, class: bleach_cleanser, shape: box, size: [0.1, 0.065, 0.25], x: 0.503, y: -0.293, yaw: 0.18}
  - {name: potted_meat_can_5, class: potted_meat_can, shape: box, size: [0.1, 0.05, 0.08], x: 0.393, y: -0.449, yaw: -0.104}
  - {name: apple_6, class: apple, shape: cylinder, radius: 0.037, height: 0.075, x: 0.14, y: 0.173, yaw: 2.347}
