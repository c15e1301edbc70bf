# Uneven ground (issue #13): the robot starts on a level that ends 0.45 m ahead of its
# front feet in a full-width step down of 0.10 m. The issue's claim is the expect: section
# (walknet_behaviour check); tests/robustness/
# terrain_scenarios_test.cpp walks it at 0.1, 0.2 and 0.3 m/s (docs/controller.md says what holds).
name: step_down_0.10
description: A full-width step down of 0.10 m at x = 0.7 m.
robot: ../robots/stick_insect.yaml
run: {duration: 30, v_ref: 0.15, yaw_rate: 0}
world:
  steps: [{x: 0.7, z: -0.10}]
expect:
  fell: false
  distance_m: {min: 2.0}   # the whole body down the step
