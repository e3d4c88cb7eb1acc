# Generated small scene 7 of the easy generator at the default mount of issue 9 (opening 0.25 m, floor
# 0.15 m), frozen for test_pipeline (found by running the bench on it: IAS + SAS fails, MAS succeeds).
name: easy_small_7
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.578
  width: 0.803
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: apple_0, class: apple, shape: cylinder, radius: 0.037, height: 0.075, x: 0.089, y: -0.166, yaw: 0.179}
  - {name: chips_can_1, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.05, y: 0.04, yaw: -0.227}
  - {name: chips_can_2, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.352, y: 0.032, yaw: -0.403}
  - {name: apple_3, class: apple, shape: cylinder, radius: 0.037, height: 0.075, x: 0.222, y: -0.153, yaw: 2.893, target: true}
  - {name: soup_can_4, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.264, y: -0.255, yaw: 2.658}
  - {name: potted_meat_can_5, class: potted_meat_can, shape: box, size: [0.1, 0.05, 0.08], x: 0.101, y: 0.309, yaw: 0.195}
  - {name: sugar_box_6, class: sugar_box, shape: box, size: [0.09, 0.045, 0.175], x: 0.336, y: 0.147, yaw: -0.303}
  - {name: gelatin_box_7, class: gelatin_box, shape: box, size: [0.085, 0.03, 0.07], x: 0.38, y: -0.268, yaw: 2.648}
  - {name: bleach_cleanser_8, class: bleach_cleanser, shape: box, size: [0.1, 0.065, 0.25], x: 0.184, y: 0.232, yaw: -3.074}
