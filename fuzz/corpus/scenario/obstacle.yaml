# A block higher than the body's clearance (0.15 m) across the path, 0.25 m ahead of the
# front feet, and a low step after it (Cruse et al. 1998, p. 635: climbing over obstacles
# with the swing avoidance reflex). A swing leg that hits a block raises r1-r4.
name: obstacle
description: A 0.25 m block across the path at x = 0.65 m, then a 0.06 m step.
robot: ../robots/stick_insect.yaml
world:
  blocks:
    - {x: [0.65, 0.85], y: [-1.0, 1.0], height: 0.25}   # higher than the body clearance
    - {x: [1.60, 3.00], y: [-1.0, 1.0], height: 0.06}   # a step up
