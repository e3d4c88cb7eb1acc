name: s000
cabinet:
  pose: {x: 0.45, y: 0.0, z: 0.0, yaw: 0.0}
  depth: 0.60
  width: 0.90
  height: 0.40
  wall_thickness: 0.03
objects:
  - {name: mustard_0, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.45, y: 0.10, yaw: 0.3, target: true}
  - {name: can_1, class: soup_can, shape: cylinder, radius: 0.034, height: 0.10, x: 0.20, y: 0.05, yaw: 0.0}
