# Broken on purpose: two targets. The simulator must refuse it and keep the scene it has.
name: two_targets
cabinet: {depth: 0.6, width: 0.9, height: 0.4, wall_thickness: 0.03}
objects:
  - {name: can_0, class: soup_can, shape: cylinder, radius: 0.034, height: 0.10, x: 0.2, y: 0.0, target: true}
  - {name: can_1, class: soup_can, shape: cylinder, radius: 0.034, height: 0.10, x: 0.3, y: 0.2, target: true}
