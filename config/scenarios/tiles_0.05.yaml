# Uneven ground (issue #13): random tiles 10 cm square, each 0-5 cm high (a third of the
# body's clearance), from 0.45 m ahead of the front feet on, 3 m wide. The issue's claim
# is the expect: section (walknet_behaviour check); tests/robustness/
# terrain_scenarios_test.cpp walks it at 0.1, 0.2 and 0.3 m/s (docs/controller.md says what holds).
name: tiles_0.05
description: Random tiles 0.1 m square, 0-0.05 m high, from x = 0.7 m.
robot: ../robots/stick_insect.yaml
run: {duration: 30, v_ref: 0.15, yaw_rate: 0}
world:
  tiles: [{x: [0.7, 8.0], y: [-1.5, 1.5], size: 0.1, height: [0.0, 0.05], seed: 1}]
expect:
  fell: false
  distance_m: {min: 3.0}
