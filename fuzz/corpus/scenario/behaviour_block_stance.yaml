# Perturbation: R2's stance movement is blocked for 0.5 s while walking (Cruse et al. 1998,
# p. 635; docs/model.md "Behaviour targets": normal coordination is back within about
# two steps). The analyser (walknet_analyse --scenario, which scripts/walk passes) compares
# R2's phase against R1, R3 and L2 after the block with the phases before it.
name: block_stance
description: R2's joints frozen in stance from 6.0 s to 6.5 s, walking at 0.2 m/s.
robot: ../../robots/stick_insect.yaml
run: {duration: 16, v_ref: 0.2, yaw_rate: 0}
world:
  block_stance:
    - {leg: R2, from: 6.0, to: 6.5}
expect:
  fell: false
  recovery.0.steps_to_recover: {max: 2}   # "within about two steps"
