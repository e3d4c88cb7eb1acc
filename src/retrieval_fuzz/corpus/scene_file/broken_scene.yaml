# Broken on purpose (negative radius): the driver must refuse it and keep its scene.
name: broken
cabinet: {depth: 0.6, width: 0.9, height: 0.4, wall_thickness: 0.03}
objects:
  - {name: can_0, class: soup_can, shape: cylinder, radius: -0.03, height: 0.10, x: 0.2, y: 0.0, target: true}
