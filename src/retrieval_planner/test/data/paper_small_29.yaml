# Generated small scene 29 of the paper style at issue 9's mount, frozen for test_planners' widening test
# (found by searching 120 generated scenes: OR-MCTS without widening dies, with it succeeds).
name: small_29
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.646
  width: 0.946
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: chips_can_0, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.047, y: 0.305, yaw: 0.352}
  - {name: soup_can_1, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.25, y: 0.305, yaw: -1.6, target: true}
  - {name: chips_can_2, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.178, y: 0.13, yaw: 2.392}
  - {name: pudding_box_3, class: pudding_box, shape: box, size: [0.11, 0.035, 0.09], x: 0.37, y: 0.159, yaw: 1.104}
  - {name: mustard_bottle_4, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.187, y: 0.403, yaw: -1.76}
  - {name: orange_5, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.274, y: 0.156, yaw: 1.055}
