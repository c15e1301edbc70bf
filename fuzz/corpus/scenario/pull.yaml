# A brief pull backwards on the body (the insect must not walk backwards afterwards,
# Cruse et al. 1998, p. 634, "walking on"). The stance legs follow passively.
name: pull
description: The body is pulled backwards at 5 cm/s from 2.0 s to 2.5 s.
robot: ../robots/stick_insect.yaml
world:
  pull:
    - {from: 2.0, to: 2.5, velocity: [-0.05, 0.0, 0.0]}
