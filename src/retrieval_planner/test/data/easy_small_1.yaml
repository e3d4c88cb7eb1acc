# Generated small scene 1 of the first (easy) generator, frozen for test_pipeline (which found its
# behaviour by running the bench on it).
name: small_1
cabinet:
  pose: {x: 0.3, y: 0, z: 0.05, yaw: 0}
  depth: 0.613
  width: 0.949
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: chips_can_0, class: chips_can, shape: cylinder, radius: 0.037, height: 0.25, x: 0.058, y: -0.218, yaw: 0.897}
  - {name: orange_1, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.075, y: -0.009, yaw: 0.545}
  - {name: potted_meat_can_2, class: potted_meat_can, shape: box, size: [0.1, 0.05, 0.08], x: 0.254, y: -0.001, yaw: 2.778}
  - {name: mustard_bottle_3, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.322, y: 0.121, yaw: 3.048}
  - {name: mustard_bottle_4, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.336, y: 0.32, yaw: -3.012}
  - {name: chips_can_5, class: chips_can, shape: cylinder, radius: 0.037, height: 0.25, x: 0.347, y: -0.146, yaw: 0.677}
  - {name: sugar_box_6, class: sugar_box, shape: box, size: [0.09, 0.045, 0.175], x: 0.186, y: 0.201, yaw: -0.277}
  - {name: bleach_cleanser_7, class: bleach_cleanser, shape: box, size: [0.1, 0.065, 0.25], x: 0.197, y: -0.225, yaw: -0.038, target: true}
  - {name: gelatin_box_8, class: gelatin_box, shape: box, size: [0.085, 0.03, 0.07], x: 0.147, y: 0.136, yaw: -0.376}
