# Generated small scene 69 of the paper style, frozen for test_pipeline's SAS test: the target's
# smallest swept volume passes unknown cells beside a mustard bottle that no view uncovers.
name: small_69
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.565
  width: 0.852
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: chips_can_0, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.418, y: 0.351, yaw: 0.946}
  - {name: soup_can_1, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.279, y: 0.185, yaw: -1.342}
  - {name: soup_can_2, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.272, y: 0.345, yaw: 0.686, target: true}
  - {name: mustard_bottle_3, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.119, y: 0.271, yaw: 2.457}
  - {name: mustard_bottle_4, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.454, y: 0.232, yaw: -2.178}
  - {name: gelatin_box_5, class: gelatin_box, shape: box, size: [0.085, 0.03, 0.07], x: 0.343, y: 0.26, yaw: 2.946}
  - {name: orange_6, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.184, y: 0.154, yaw: 1.224}
