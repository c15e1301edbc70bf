# Uneven ground (issue #13): onto a full-width platform 0.10 m high and 1 m long, and off
# it again. The issue's claim is the expect: section (walknet_behaviour check); tests/robustness/
# terrain_scenarios_test.cpp walks it at 0.1, 0.2 and 0.3 m/s (docs/controller.md says what holds).
name: platform_0.10
description: A full-width platform 0.10 m high from x = 0.7 m to 1.7 m.
robot: ../robots/stick_insect.yaml
run: {duration: 30, v_ref: 0.15, yaw_rate: 0}
world:
  steps: [{x: 0.7, z: 0.10}, {x: 1.7, z: 0.0}]
expect:
  fell: false
  distance_m: {min: 2.5}   # up, across and down again, the hind legs past the far edge
