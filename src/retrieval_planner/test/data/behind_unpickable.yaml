# The target stands behind a ring of coffee cans too wide for the jaws: every path meets one.
name: behind_unpickable
cabinet:
  pose: {x: 0.30, y: 0.0, z: 0.25, yaw: 0.0}
  depth: 0.60
  width: 0.90
  height: 0.40
objects:
  - {name: soup_0, class: tomato_soup_can, shape: cylinder, radius: 0.034, height: 0.10, x: 0.45, y: 0.0, target: true}
  - {name: coffee_1, class: master_chef_can, shape: cylinder, radius: 0.051, height: 0.14, x: 0.30, y: 0.0}
  - {name: coffee_2, class: master_chef_can, shape: cylinder, radius: 0.051, height: 0.14, x: 0.30, y: 0.13}
  - {name: coffee_3, class: master_chef_can, shape: cylinder, radius: 0.051, height: 0.14, x: 0.30, y: -0.13}
  - {name: coffee_4, class: master_chef_can, shape: cylinder, radius: 0.051, height: 0.14, x: 0.42, y: 0.16}
  - {name: coffee_5, class: master_chef_can, shape: cylinder, radius: 0.051, height: 0.14, x: 0.42, y: -0.16}
  - {name: coffee_6, class: master_chef_can, shape: cylinder, radius: 0.051, height: 0.14, x: 0.53, y: 0.12}
  - {name: coffee_7, class: master_chef_can, shape: cylinder, radius: 0.051, height: 0.14, x: 0.53, y: -0.12}
