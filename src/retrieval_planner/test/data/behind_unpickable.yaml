# The target stands behind a ring of pitchers too wide for the jaws and too tall to reach over:
# every path meets one.
name: behind_unpickable
cabinet:
  pose: {x: 0.30, y: 0.0, z: 0.25, yaw: 0.0}
  depth: 0.60
  width: 0.90
  height: 0.40
objects:
  - {name: soup_0, class: tomato_soup_can, shape: cylinder, radius: 0.034, height: 0.10, x: 0.45, y: 0.0, target: true}
  - {name: pitcher_1, class: pitcher_base, shape: cylinder, radius: 0.054, height: 0.30, x: 0.30, y: 0.0}
  - {name: pitcher_2, class: pitcher_base, shape: cylinder, radius: 0.054, height: 0.30, x: 0.30, y: 0.13}
  - {name: pitcher_3, class: pitcher_base, shape: cylinder, radius: 0.054, height: 0.30, x: 0.30, y: -0.13}
  - {name: pitcher_4, class: pitcher_base, shape: cylinder, radius: 0.054, height: 0.30, x: 0.42, y: 0.16}
  - {name: pitcher_5, class: pitcher_base, shape: cylinder, radius: 0.054, height: 0.30, x: 0.42, y: -0.16}
  - {name: pitcher_6, class: pitcher_base, shape: cylinder, radius: 0.054, height: 0.30, x: 0.53, y: 0.12}
  - {name: pitcher_7, class: pitcher_base, shape: cylinder, radius: 0.054, height: 0.30, x: 0.53, y: -0.12}
