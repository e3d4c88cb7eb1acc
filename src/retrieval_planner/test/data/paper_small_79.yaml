# Generated small scene 79 of the paper style, frozen for test_pipeline's FAS test: after IAS the
# unknown cells of V_target lie in several clusters that one view sees most of.
name: small_79
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.606
  width: 0.948
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: apple_0, class: apple, shape: cylinder, radius: 0.037, height: 0.075, x: 0.192, y: -0.25, yaw: -1.983}
  - {name: orange_1, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.197, y: -0.153, yaw: -0.31, target: true}
  - {name: cracker_box_2, class: cracker_box, shape: box, size: [0.16, 0.06, 0.21], x: 0.261, y: -0.028, yaw: -2.684}
  - {name: gelatin_box_3, class: gelatin_box, shape: box, size: [0.085, 0.03, 0.07], x: 0.389, y: -0.219, yaw: 1.055}
  - {name: sugar_box_4, class: sugar_box, shape: box, size: [0.09, 0.045, 0.175], x: 0.065, y: -0.107, yaw: 2.564}
  - {name: chips_can_5, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.135, y: 0.051, yaw: 0.512}
