# A chips can of 76 mm: the 2F-85's jaws (85 mm stroke) close on it.
name: chips_can_76mm
cabinet:
  pose: {x: 0.30, y: 0.0, z: 0.05, yaw: 0.0}
  depth: 0.60
  width: 0.90
  height: 0.40
objects:
  - {name: chips_0, class: chips_can, shape: cylinder, radius: 0.038, height: 0.25, x: 0.30, y: -0.05, target: true}
