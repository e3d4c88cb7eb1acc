# The driver's default scene: a cluttered small cabinet (paper §IV sizes) at the default placement
# (no cabinet.pose: opening 0.30 m in front of the base). The target stands behind two objects.
name: default_small
cabinet:
  depth: 0.60
  width: 0.90
  height: 0.40
  wall_thickness: 0.03
objects:
  - {name: mustard_0, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.40, y: 0.02, yaw: 0.0, target: true}
  - {name: soup_can_1, class: soup_can, shape: cylinder, radius: 0.034, height: 0.10, x: 0.18, y: 0.02}
  - {name: cracker_box_2, class: cracker_box, shape: box, size: [0.06, 0.16, 0.21], x: 0.25, y: -0.12, yaw: 0.2}
  - {name: soup_can_3, class: soup_can, shape: cylinder, radius: 0.034, height: 0.10, x: 0.20, y: 0.16}
  - {name: chips_can_4, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.48, y: -0.25}
  - {name: sugar_box_5, class: sugar_box, shape: box, size: [0.09, 0.04, 0.175], x: 0.50, y: 0.25, yaw: -0.5}
  - {name: banana_6, class: banana, shape: box, size: [0.18, 0.04, 0.04], x: 0.15, y: -0.32, yaw: 0.8}
