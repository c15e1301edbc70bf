# One leg stopped briefly during stance (docs/model.md, "Behaviour targets": normal
# coordination is back within about two steps). Its joints are frozen; the foot leaves
# the body fit and is dragged along the ground.
name: block_stance
description: R2's stance movement blocked from 5.0 s to 5.5 s.
robot: ../robots/stick_insect.yaml
world:
  block_stance:
    - {leg: R2, from: 5.0, to: 5.5}
