# Curve walking, yaw_rate_ref = 0.1 rad/s at v_ref = 0.2 m/s (Cruse et al. 1998, p. 634;
# docs/model.md "Behaviour targets": the turning direction and tightness follow
# yaw_rate_ref, the walk is straight at zero). scripts/behaviour compares the radii of the
# curve_* runs: a larger reference turns tighter.
name: curve_left_0.1
description: Flat ground, v_ref 0.2 m/s, yaw_rate_ref 0.1 rad/s (+ = left).
robot: ../../robots/stick_insect.yaml
run: {duration: 14, v_ref: 0.2, yaw_rate: 0.1}
expect:
  fell: false
  turning.direction: left

