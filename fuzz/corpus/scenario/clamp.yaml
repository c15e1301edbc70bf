# Three tarsi clamped to the ground for 3 s (the paper's righting experiment starts from
# such a fall, Cruse et al. 1998, p. 635): walking against them makes the body fall; after
# the clamps release, the legs stand it up again without special recovery code.
name: clamp
description: L1, R2 and L3 clamped to the ground from 2 s to 5 s.
robot: ../robots/stick_insect.yaml
world:
  clamp_foot:
    - {leg: L1, from: 2.0, to: 5.0}
    - {leg: R2, from: 2.0, to: 5.0}
    - {leg: L3, from: 2.0, to: 5.0}
