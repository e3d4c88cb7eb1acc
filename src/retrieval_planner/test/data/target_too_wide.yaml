# The target, a coffee can of 102 mm, is too wide for the jaws every way.
name: too_wide
cabinet:
  pose: {x: 0.30, y: 0.0, z: 0.05, yaw: 0.0}
  depth: 0.60
  width: 0.90
  height: 0.40
objects:
  - {name: coffee_0, class: master_chef_can, shape: cylinder, radius: 0.051, height: 0.14, x: 0.30, y: 0.0, target: true}
