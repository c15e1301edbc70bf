# Changed geometry: every segment 20 % longer and small fixed errors in every joint axis
# (robots/stick_insect_long_axis_error.yaml). The controller is not told; it still walks.
name: changed_geometry
description: Robot 1.2 times as large with joint axes tilted up to 2 deg, walking at 0.2 m/s.
robot: ../../robots/stick_insect_long_axis_error.yaml
run: {duration: 15, v_ref: 0.2, yaw_rate: 0}
expect:
  fell: false
  mean_speed_mps: {min: 0.15, max: 0.25}   # keeps walking, at v_ref (within 25 %)
  legs.L1.steps: {min: 5}
  legs.R3.steps: {min: 5}
