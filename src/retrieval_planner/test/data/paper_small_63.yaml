# Generated small scene 63 of the paper style, frozen for test_pipeline's IAS + FAS test: after IAS
# V_target is mostly unknown (FAS aimed at the clusters holding its cells took 9 views; SAS, aimed at the cells, 3).
name: small_63
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.61
  width: 0.86
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: soup_can_0, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.419, y: -0.204, yaw: -1.055}
  - {name: cracker_box_1, class: cracker_box, shape: box, size: [0.16, 0.06, 0.21], x: 0.252, y: -0.189, yaw: -1.513, target: true}
  - {name: orange_2, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.052, y: -0.241, yaw: 1.59}
  - {name: orange_3, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.342, y: -0.349, yaw: -1.129}
  - {name: bleach_cleanser_4, class: bleach_cleanser, shape: box, size: [0.1, 0.065, 0.25], x: 0.146, y: -0.298, yaw: -2.597}
  - {name: mustard_bottle_5, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.118, y: -0.087, yaw: -3.039}
  - {name: mug_6, class: mug, shape: cylinder, radius: 0.045, height: 0.08, x: 0.357, y: -0.065, yaw: 3.053}
  - {name: chips_can_7, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.227, y: -0.379, yaw: 2.411}
