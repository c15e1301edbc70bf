# Uneven ground (issue #13): walking across a 15 degree slope: the ground rises to the
# robot's left (0.536 m over 2 m of y) under the whole walk, so the left feet stand about
# 13 cm above the right ones. tests/robustness/terrain_scenarios_test.cpp walks it at 0.1,
# 0.2 and 0.3 m/s (docs/controller.md says what holds).
name: ramp_across_15
description: Across a 15 degree slope rising to the left, y from -1 m to 1 m.
robot: ../robots/stick_insect.yaml
run: {duration: 30, v_ref: 0.15, yaw_rate: 0}
world:
  ramps: [{y: [-1.0, 1.0], rise: 0.536}]
expect:
  fell: false
  distance_m: {min: 2.0}
