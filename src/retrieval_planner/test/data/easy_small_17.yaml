# Generated small scene 17 of the first (easy) generator, frozen: the placement dead ends of
# Planners.WideningOffersFartherPlacesWhenTheClosestLeadNowhere depend on exactly this layout.
name: small_17
cabinet:
  pose: {x: 0.3, y: 0, z: 0.05, yaw: 0}
  depth: 0.6
  width: 0.878
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: apple_0, class: apple, shape: cylinder, radius: 0.037, height: 0.075, x: 0.057, y: 0.213, yaw: -0.83}
  - {name: chips_can_1, class: chips_can, shape: cylinder, radius: 0.037, height: 0.25, x: 0.171, y: 0.226, yaw: 1.811}
  - {name: chips_can_2, class: chips_can, shape: cylinder, radius: 0.037, height: 0.25, x: 0.225, y: -0.198, yaw: -1.373}
  - {name: bleach_cleanser_3, class: bleach_cleanser, shape: box, size: [0.1, 0.065, 0.25], x: 0.147, y: -0.314, yaw: -0.043}
  - {name: chips_can_4, class: chips_can, shape: cylinder, radius: 0.037, height: 0.25, x: 0.257, y: 0.358, yaw: 2.489}
  - {name: sugar_box_5, class: sugar_box, shape: box, size: [0.09, 0.045, 0.175], x: 0.124, y: 0.333, yaw: 2.815}
  - {name: chips_can_6, class: chips_can, shape: cylinder, radius: 0.037, height: 0.25, x: 0.307, y: 0.211, yaw: 1.253, target: true}
  - {name: orange_7, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.117, y: -0.184, yaw: 1.33}
  - {name: chips_can_8, class: chips_can, shape: cylinder, radius: 0.037, height: 0.25, x: 0.275, y: 0.071, yaw: -2.604}
