# The open obstacle problem, not a claim: a block across the whole path that the body itself
# must pass over, higher (0.25 m) than the body's clearance (0.15 m), and a low step after it;
# the robot falls on it today (docs/behaviour.md, "4. Obstacle", and "Changes made": not
# done). The claim that holds, legs stepping over a thin bar while the body walks on beside
# it, is behaviour/obstacle.yaml. A swing leg that hits a block raises r1-r4 (Cruse et al.
# 1998, p. 635: climbing over obstacles with the swing avoidance reflex).
name: obstacle_full_width_0.25
description: A 0.25 m block across the whole path at x = 0.65 m, then a 0.06 m step.
robot: ../robots/stick_insect.yaml
world:
  blocks:
    - {x: [0.65, 0.85], y: [-1.0, 1.0], height: 0.25}   # higher than the body clearance
    - {x: [1.60, 3.00], y: [-1.0, 1.0], height: 0.06}   # a step up
