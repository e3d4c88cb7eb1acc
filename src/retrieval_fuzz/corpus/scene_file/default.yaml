# The driver's default scene: generated small scene 9 (retrieval_core::generateScene(9, kSmall), paper
# §IV sizes), saved at the default placement (no cabinet.pose: opening 0.30 m in front of the base).
# The target, apple_5, cannot be retrieved without moving another object (the generator checks this
# on the true scene; OR-MCTS moves chips_can_0). 95 cells of 1 cm across.
name: default_small
cabinet:
  depth: 0.636
  width: 0.95
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: chips_can_0, class: chips_can, shape: cylinder, radius: 0.037, height: 0.25, x: 0.063, y: 0.327, yaw: 0.847}
  - {name: potted_meat_can_1, class: potted_meat_can, shape: box, size: [0.1, 0.05, 0.08], x: 0.239, y: -0.252, yaw: 0.333}
  - {name: gelatin_box_2, class: gelatin_box, shape: box, size: [0.085, 0.03, 0.07], x: 0.328, y: 0.24, yaw: -0.062}
  - {name: orange_3, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.333, y: 0.036, yaw: -2.199}
  - {name: gelatin_box_4, class: gelatin_box, shape: box, size: [0.085, 0.03, 0.07], x: 0.225, y: 0.198, yaw: -0.299}
  - {name: apple_5, class: apple, shape: cylinder, radius: 0.037, height: 0.075, x: 0.196, y: 0.32, yaw: -1.401, target: true}
  - {name: sugar_box_6, class: sugar_box, shape: box, size: [0.09, 0.045, 0.175], x: 0.127, y: -0.157, yaw: 0.227}
  - {name: mustard_bottle_7, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.335, y: -0.399, yaw: -0.357}
  - {name: soup_can_8, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.308, y: -0.132, yaw: 2.683}

