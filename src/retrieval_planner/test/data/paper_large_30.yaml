# Generated large scene 30 of the paper style, frozen for test_pipeline's IAS test: after IAS the
# target's smallest swept volume crosses unknown space, and a path around it exists.
name: large_30
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.832
  width: 1.144
  height: 0.55
  wall_thickness: 0.03
objects:
  - {name: pudding_box_0, class: pudding_box, shape: box, size: [0.11, 0.035, 0.09], x: 0.403, y: 0.168, yaw: -0.269}
  - {name: cracker_box_1, class: cracker_box, shape: box, size: [0.16, 0.06, 0.21], x: 0.418, y: 0.001, yaw: 1.455}
  - {name: mug_2, class: mug, shape: cylinder, radius: 0.045, height: 0.08, x: 0.195, y: -0.149, yaw: 3.132}
  - {name: bleach_cleanser_3, class: bleach_cleanser, shape: box, size: [0.1, 0.065, 0.25], x: 0.106, y: 0.154, yaw: -0.053}
  - {name: potted_meat_can_4, class: potted_meat_can, shape: box, size: [0.1, 0.05, 0.08], x: 0.211, y: 0.178, yaw: 1.586}
  - {name: mustard_bottle_5, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.11, y: -0.002, yaw: -1.426}
  - {name: tuna_fish_can_6, class: tuna_fish_can, shape: cylinder, radius: 0.043, height: 0.033, x: 0.362, y: -0.153, yaw: -0.627}
  - {name: apple_7, class: apple, shape: cylinder, radius: 0.037, height: 0.075, x: 0.277, y: 0.037, yaw: -1.022, target: true}
