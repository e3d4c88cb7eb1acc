# The cabinet stands 0.60 m in front of the robot: the target, 0.75 m in, is beyond the arm's reach.
name: beyond_the_arm
cabinet:
  pose: {x: 0.60, y: 0.0, z: 0.05, yaw: 0.0}
  depth: 0.90
  width: 1.00
  height: 0.55
objects:
  - {name: soup_0, class: tomato_soup_can, shape: cylinder, radius: 0.034, height: 0.10, x: 0.75, y: 0.0, target: true}
