name: small_3
cabinet:
  pose: {x: 0.3, y: 0, z: 0.05, yaw: 0}
  depth: 0.523
  width: 0.94
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: orange_0, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.12, y: -0.13, yaw: -1.393}
  - {name: orange_1, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.206, y: -0.172, yaw: 1.045}
  - {name: pudding_box_2, class: pudding_box, shape: box, size: [0.11, 0.035, 0.09], x: 0.264, y: 0.361, yaw: -2.974}
  - {name: pudding_box_3, class: pudding_box, shape: box, size: [0.11, 0.035, 0.09], x: 0.369, y: -0.133, yaw: 0.067, target: true}
  - {name: mustard_bottle_4, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.078, y: 0.246, yaw: 2.791}
  - {name: mustard_bottle_5, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.094, y: 0.127, yaw: -0.529}
  - {name: apple_6, class: apple, shape: cylinder, radius: 0.037, height: 0.075, x: 0.118, y: -0.398, yaw: 2.656}
