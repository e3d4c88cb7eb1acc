# Generated large scene 94 of the paper style (engine of issue 9's exact blocking), frozen for
# test_planners' pick-cycle test: sugar_box_3 and pudding_box_4 stand in V_target and the first pick
# of each comes within the blocking clearance of the other.
name: large_94
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.892
  width: 1.036
  height: 0.55
  wall_thickness: 0.03
objects:
  - {name: sugar_box_0, class: sugar_box, shape: box, size: [0.09, 0.045, 0.175], x: 0.713, y: -0.106, yaw: 1.765}
  - {name: bowl_1, class: bowl, shape: cylinder, radius: 0.08, height: 0.055, x: 0.586, y: -0.313, yaw: -1.565}
  - {name: chips_can_2, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.549, y: -0.036, yaw: 1.995}
  - {name: sugar_box_3, class: sugar_box, shape: box, size: [0.09, 0.045, 0.175], x: 0.311, y: -0.13, yaw: 1.835}
  - {name: pudding_box_4, class: pudding_box, shape: box, size: [0.11, 0.035, 0.09], x: 0.415, y: -0.106, yaw: -2.791}
  - {name: soup_can_5, class: soup_can, shape: cylinder, radius: 0.034, height: 0.1, x: 0.517, y: -0.146, yaw: 0.27, target: true}
  - {name: chips_can_6, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.391, y: -0.214, yaw: -1.933}
  - {name: mug_7, class: mug, shape: cylinder, radius: 0.045, height: 0.08, x: 0.409, y: 0.027, yaw: 0.343}
  - {name: apple_8, class: apple, shape: cylinder, radius: 0.037, height: 0.075, x: 0.657, y: 0.022, yaw: 0.009}
