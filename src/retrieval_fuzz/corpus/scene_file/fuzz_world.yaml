name: fuzz_world
cabinet:
  pose: {x: 0.3, y: 0, z: 0.05, yaw: 0}
  depth: 0.5
  width: 0.8
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: can_0, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.15, y: 0.1, yaw: 0}
  - {name: box_1, class: sugar_box, shape: box, size: [0.09, 0.04, 0.17], x: 0.3, y: -0.12, yaw: 0.4}
  - {name: mug_2, class: mug, shape: cylinder, radius: 0.04, height: 0.08, x: 0.35, y: 0.15, yaw: 0, target: true}
