# The obstacle claim (behaviour.obstacle): the legs step over a bar the body walks beside.
# An obstacle higher than the body clearance in the path of the left legs (Cruse et al.
# 1998, p. 635: a leg that strikes an obstacle during its swing retracts and elevates and
# renews its swing from there). The body's underside is 0.15 m above the ground (0.20 m
# insertion height less the 0.05 m it rests on); the bar is 0.20 m high and 3 cm thick,
# from 8 cm beside the body out past the left feet, so each left leg must lift its foot
# over it while the body walks on beside it. tests/integration/obstacle_sweep_test.cpp
# moves the bar through 29 placements and repeats it 0.25 m high. A block across the whole
# path, which the body itself must pass over, is ../obstacle_full_width_0.25.yaml (open).
name: obstacle
description: A 0.20 m high, 3 cm thick bar across the left legs' path at x = 0.65 m.
robot: ../../robots/stick_insect.yaml
run: {duration: 20, v_ref: 0.2, yaw_rate: 0}
world:
  blocks:
    - {x: [0.65, 0.68], y: [0.15, 0.9], height: 0.20}
expect:
  fell: false
  swing_foot_height.max_by_leg_m.L1: {min: 0.2}   # each left foot was lifted over the bar
  swing_foot_height.max_by_leg_m.L2: {min: 0.2}
  swing_foot_height.max_by_leg_m.L3: {min: 0.2}
  distance_m: {min: 2.0}                         # well past it (the hind legs at x > 1.0 m)
  mean_speed_mps: {min: 0.15, max: 0.25}        # at v_ref (within 25 %)
