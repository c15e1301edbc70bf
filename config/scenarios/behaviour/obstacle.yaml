# An obstacle higher than the body clearance (0.25 m against 0.20 m) across the path
# (Cruse et al. 1998, p. 635: the swing avoidance reflex lifts a leg that hits an obstacle
# over it). A stance foot standing at >= 0.24 m means a foot was put on the block's top;
# the body must get past the block (its hind end at x > 0.85 m) without a fall.
name: obstacle
description: A 0.25 m high, 0.2 m deep block across the path at x = 0.65 m.
robot: ../../robots/stick_insect.yaml
run: {duration: 20, v_ref: 0.2, yaw_rate: 0}
world:
  blocks:
    - {x: [0.65, 0.85], y: [-1.0, 1.0], height: 0.25}
expect:
  fell: false
  stance_foot_height.max_m: {min: 0.24}   # a foot stood on top of the block
  distance_m: {min: 1.4}                  # hind insertion (x - 0.30 m) past the block
