# Generated small scene 21 of the first (easy) generator, frozen for test_pipeline (which found its
# behaviour by running the bench on it).
name: small_21
cabinet:
  pose: {x: 0.3, y: 0, z: 0.05, yaw: 0}
  depth: 0.505
  width: 0.983
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: orange_0, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.128, y: 0.098, yaw: 2.504}
  - {name: sugar_box_1, class: sugar_box, shape: box, size: [0.09, 0.045, 0.175], x: 0.062, y: 0.042, yaw: 2.475}
  - {name: soup_can_2, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.324, y: 0.036, yaw: -1.728}
  - {name: soup_can_3, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.273, y: 0.296, yaw: 0.629}
  - {name: sugar_box_4, class: sugar_box, shape: box, size: [0.09, 0.045, 0.175], x: 0.244, y: -0.164, yaw: -0.365}
  - {name: potted_meat_can_5, class: potted_meat_can, shape: box, size: [0.1, 0.05, 0.08], x: 0.298, y: 0.203, yaw: -2.645, target: true}
  - {name: apple_6, class: apple, shape: cylinder, radius: 0.037, height: 0.075, x: 0.191, y: -0.245, yaw: 3.026}
  - {name: sugar_box_7, class: sugar_box, shape: box, size: [0.09, 0.045, 0.175], x: 0.18, y: 0.372, yaw: 0.141}
