# Flat ground, standing start: the built-in defaults of sim_kinematic, written out.
# Format: docs/simulator.md. World frame = the body frame at the start, with the ground at
# z = 0; x forward, y left, z up. Sections other programs read (supervisor, controller,
# run, expect) may be added; sim_kinematic ignores them.
name: flat
description: Flat ground, standing start.
robot: ../robots/stick_insect.yaml   # relative to this file
world:
  dt: 0.01                 # world step [s]; the leg agents run at the same rate (100 Hz)
  seed: 1                  # of the compliant-ground noise (none here): runs are reproducible
  max_joint_speed: 6.2     # commanded joint velocities are capped at this [rad/s]
  lift_off_height: 0.005   # a stance foot commanded this far above its ground point lifts off [m]
  start:                   # standing posture: each foot relative to its own leg insertion [m]
    height: 0.20           # foot z = -height (body origin 0.20 m above the ground)
    stance_width: 0.243    # |y| offset of the foot from the insertion
    # x offsets, staggered so that not all legs reach their PEP at once
    foot_x: {L1: 0.104, L2: 0.008, L3: -0.136, R1: 0.016, R2: 0.072, R3: -0.064}
  blocks: []               # boxes on the ground: {x: [lo, hi], y: [lo, hi], height}
  compliant: []            # soft patches: {x, y, sink_rate, max_sink, drift}
  clamp_foot: []           # {leg, from, to}: the tarsus cannot leave the ground
  block_stance: []         # {leg, from, to}: the leg's joints are frozen while it stands
  pull: []                 # {from, to, velocity: [vx, vy, vz]}: the body is displaced
