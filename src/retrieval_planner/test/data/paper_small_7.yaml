name: small_7
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.578
  width: 0.803
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: cracker_box_0, class: cracker_box, shape: box, size: [0.16, 0.06, 0.21], x: 0.486, y: 0.045, yaw: -2.557}
  - {name: orange_1, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.326, y: 0.013, yaw: -2.04}
  - {name: cracker_box_2, class: cracker_box, shape: box, size: [0.16, 0.06, 0.21], x: 0.416, y: 0.207, yaw: 2.875, target: true}
  - {name: gelatin_box_3, class: gelatin_box, shape: box, size: [0.085, 0.03, 0.07], x: 0.235, y: 0.12, yaw: 1.55}
  - {name: chips_can_4, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.264, y: 0.259, yaw: -1.02}
  - {name: soup_can_5, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.397, y: 0.338, yaw: 1.7}
  - {name: tuna_fish_can_6, class: tuna_fish_can, shape: cylinder, radius: 0.043, height: 0.033, x: 0.322, y: 0.13, yaw: -1.206}
