# Uneven ground (issue #13): a gap narrower than a step — 6 cm wide, 0.10 m deep, full
# width — between the level the robot starts on and the next. A foot that comes down in
# it lands on its floor; one that moves into its far side stops at the face
# (docs/simulator.md, "Terrain"). The controller is not asked to avoid it.
name: gap_0.10
description: A full-width gap 6 cm wide and 0.10 m deep at x = 0.9 m.
robot: ../robots/stick_insect.yaml
run: {duration: 30, v_ref: 0.15, yaw_rate: 0}
world:
  steps: [{x: 0.9, z: -0.10}, {x: 0.96, z: 0.0}]
expect:
  fell: false
  distance_m: {min: 2.0}
