# Generated small scene 17 of the paper style at issue 9's mount, frozen for test_planners' turned-place test:
# the cracker box in V_target is picked by an angled grasp that reaches no place as the box stood.
name: small_17
cabinet:
  pose: {x: 0.25, y: 0, z: 0.15, yaw: 0}
  depth: 0.6
  width: 0.878
  height: 0.4
  wall_thickness: 0.03
objects:
  - {name: mustard_bottle_0, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.17, y: -0.016, yaw: -2.157, target: true}
  - {name: chips_can_1, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.343, y: 0.04, yaw: 3.062}
  - {name: cracker_box_2, class: cracker_box, shape: box, size: [0.16, 0.06, 0.21], x: 0.149, y: -0.164, yaw: -2.428}
  - {name: tuna_fish_can_3, class: tuna_fish_can, shape: cylinder, radius: 0.043, height: 0.033, x: 0.162, y: 0.129, yaw: 0.956}
  - {name: orange_4, class: orange, shape: cylinder, radius: 0.035, height: 0.07, x: 0.066, y: 0.076, yaw: -1.742}
  - {name: master_chef_can_5, class: master_chef_can, shape: cylinder, radius: 0.051, height: 0.14, x: 0.318, y: -0.132, yaw: 0.091}
