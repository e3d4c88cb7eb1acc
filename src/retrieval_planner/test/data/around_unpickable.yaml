# One coffee can, too wide for the jaws, stands straight in front of the target: the path goes
# around it.
name: around_unpickable
cabinet:
  pose: {x: 0.30, y: 0.0, z: 0.25, yaw: 0.0}
  depth: 0.60
  width: 0.90
  height: 0.40
objects:
  - {name: soup_0, class: tomato_soup_can, shape: cylinder, radius: 0.034, height: 0.10, x: 0.40, y: 0.15, target: true}
  - {name: coffee_1, class: master_chef_can, shape: cylinder, radius: 0.051, height: 0.14, x: 0.22, y: 0.15}
