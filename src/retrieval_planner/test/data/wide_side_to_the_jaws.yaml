# A mustard bottle turned so that jaws closing across the cabinet meet its wide side (95 mm; its
# narrow side, 60 mm, faces the opening). The first grasp set (yaws within 80 deg, level or 15 deg
# down) had no grasp of it the jaws fit.
name: wide_side_towards_the_jaws
cabinet:
  pose: {x: 0.30, y: 0.0, z: 0.05, yaw: 0.0}
  depth: 0.60
  width: 0.90
  height: 0.55
objects:
  - {name: mustard_0, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.35, y: 0.05, yaw: 1.5708, target: true}
