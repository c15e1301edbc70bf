# Curve walking, yaw_rate_ref = 0 rad/s at v_ref = 0.2 m/s (Cruse et al. 1998, p. 634;
# docs/model.md "Behaviour targets": the turning direction and tightness follow
# yaw_rate_ref, the walk is straight at zero). scripts/behaviour compares the radii of the
# curve_* runs: a larger reference turns tighter.
name: curve_straight
description: Flat ground, v_ref 0.2 m/s, yaw_rate_ref 0 rad/s (+ = left).
robot: ../../robots/stick_insect.yaml
run: {duration: 14, v_ref: 0.2, yaw_rate: 0}
expect:
  fell: false
  turning.direction: straight
  turning.heading_change_deg: {min: -10, max: 10}   # over the 12 s window
  turning.lateral_drift_m: {min: -0.15, max: 0.15}
