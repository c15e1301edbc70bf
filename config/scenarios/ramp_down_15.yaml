# Uneven ground (issue #13): a full-width ramp of 15 degrees down (0.268 m over 1 m), from
# 0.45 m ahead of the front feet; level again beyond it. tests/robustness/
# terrain_scenarios_test.cpp walks it at 0.1, 0.2 and 0.3 m/s (docs/controller.md says what holds).
name: ramp_down_15
description: A full-width 15 degree ramp down, from x = 0.7 m to 1.7 m.
robot: ../robots/stick_insect.yaml
run: {duration: 30, v_ref: 0.15, yaw_rate: 0}
world:
  ramps: [{x: [0.7, 1.7], rise: -0.268}]
expect:
  fell: false
  distance_m: {min: 2.0}   # the whole body over the ramp
