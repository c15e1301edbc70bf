# Injured leg: half of the left middle tibia removed (Cruse et al. 1998, p. 635: the
# animal keeps walking with an injured leg). Only the world's geometry changes; the
# controller is the same.
name: injured_leg
description: L2's tibia 0.15 m instead of 0.30 m, walking at 0.2 m/s.
robot: ../../robots/stick_insect_short_tibia.yaml
run: {duration: 15, v_ref: 0.2, yaw_rate: 0}
expect:
  fell: false
  mean_speed_mps: {min: 0.15, max: 0.25}   # keeps walking, at v_ref (within 25 %)
  legs.L2.steps: {min: 5}        # the injured leg still steps
