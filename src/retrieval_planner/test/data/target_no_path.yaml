# A tall chips can deep in a low cabinet with its floor 5 cm above the robot base: the arm reaches
# every grasp, but no grasp or way in keeps the arm clear of the cabinet.
name: deep_in_a_low_cabinet
cabinet:
  pose: {x: 0.30, y: 0.0, z: 0.05, yaw: 0.0}
  depth: 0.60
  width: 0.90
  height: 0.40
objects:
  - {name: chips_0, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.45, y: 0.0, target: true}
