# Generated large scene 8 of the paper style at the mount before issue 9's survey (x 0.30, z 0.05),
# frozen for test_planners' pick-cycle test: chips_can_3 and soup_can_4 stand in V_target and the first
# pick of each sweeps the other.
name: large_8
cabinet:
  pose: {x: 0.3, y: 0, z: 0.05, yaw: 0}
  depth: 0.824
  width: 1.122
  height: 0.55
  wall_thickness: 0.03
objects:
  - {name: bowl_0, class: bowl, shape: cylinder, radius: 0.08, height: 0.055, x: 0.424, y: -0.272, yaw: -1.534}
  - {name: cracker_box_1, class: cracker_box, shape: box, size: [0.16, 0.06, 0.21], x: 0.719, y: -0.426, yaw: 2.051}
  - {name: gelatin_box_2, class: gelatin_box, shape: box, size: [0.085, 0.03, 0.07], x: 0.572, y: -0.295, yaw: -2}
  - {name: chips_can_3, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.371, y: -0.512, yaw: -0.651}
  - {name: soup_can_4, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.325, y: -0.419, yaw: 1.125}
  - {name: pudding_box_5, class: pudding_box, shape: box, size: [0.11, 0.035, 0.09], x: 0.52, y: -0.456, yaw: 0.35, target: true}
