name: small_1
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.613
  width: 0.949
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: soup_can_0, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.391, y: 0.181, yaw: 0.091}
  - {name: chips_can_1, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.559, y: 0.386, yaw: -1.736}
  - {name: soup_can_2, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.447, y: 0.269, yaw: -3.082}
  - {name: chips_can_3, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.421, y: 0.394, yaw: -3.122, target: true}
  - {name: master_chef_can_4, class: master_chef_can, shape: cylinder, radius: 0.051, height: 0.14, x: 0.322, y: 0.309, yaw: 0.635}
  - {name: chips_can_5, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.215, y: 0.365, yaw: 0.143}
  - {name: gelatin_box_6, class: gelatin_box, shape: box, size: [0.085, 0.03, 0.07], x: 0.495, y: 0.193, yaw: -3.08}
  - {name: chips_can_7, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.557, y: 0.283, yaw: 1.26}
