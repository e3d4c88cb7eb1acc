name: easy_small_2
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.618
  width: 0.95
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: apple_0, class: apple, shape: cylinder, radius: 0.037, height: 0.075, x: 0.181, y: -0.081, yaw: -1.247}
  - {name: pudding_box_1, class: pudding_box, shape: box, size: [0.11, 0.035, 0.09], x: 0.343, y: -0.07, yaw: 0.375, target: true}
  - {name: bleach_cleanser_2, class: bleach_cleanser, shape: box, size: [0.1, 0.065, 0.25], x: 0.07, y: -0.124, yaw: -2.973}
  - {name: sugar_box_3, class: sugar_box, shape: box, size: [0.09, 0.045, 0.175], x: 0.136, y: -0.23, yaw: -0.379}
  - {name: soup_can_4, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.253, y: -0.41, yaw: 0.243}
  - {name: chips_can_5, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.062, y: 0.063, yaw: 2.715}
  - {name: gelatin_box_6, class: gelatin_box, shape: box, size: [0.085, 0.03, 0.07], x: 0.171, y: 0.329, yaw: -2.687}
  - {name: mustard_bottle_7, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.404, y: -0.389, yaw: -0.066}
  - {name: mustard_bottle_8, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.38, y: -0.159, yaw: 0.387}
