# Uneven ground (issue #13): a full-width step up of 0.15 m — the body's whole
# clearance — 0.45 m ahead of the front feet. The issue's claim is the expect:
# section (walknet_behaviour check); tests/robustness/
# terrain_scenarios_test.cpp walks it at 0.1, 0.2 and 0.3 m/s (docs/controller.md says what holds).
name: step_up_0.15
description: A full-width step up of 0.15 m at x = 0.7 m.
robot: ../robots/stick_insect.yaml
run: {duration: 30, v_ref: 0.15, yaw_rate: 0}
world:
  steps: [{x: 0.7, z: 0.15}]
expect:
  fell: false
  distance_m: {min: 2.0}   # the whole body up on the step
