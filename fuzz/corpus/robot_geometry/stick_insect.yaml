# A stick-insect-proportioned hexapod at robot scale (the HECTOR numbers of later Walknet
# work; docs/model.md "Geometry"). Body frame: x forward, y left, z up, origin at
# the height of the leg insertions, between the middle legs.
name: stick_insect
body:
  centre_of_mass: [0.0, 0.0, 0.0]   # [m]
  mass: 12.0                        # [kg]
  length: 0.93                      # front + middle + hind segment: 0.22 + 0.35 + 0.36 [m]
  width: 0.14                       # [m]
  rest_height: 0.05                 # body origin above ground when the body lies down [m]
leg_defaults:
  coxa: 0.03                        # [m]
  femur: 0.26                       # [m]
  tibia: 0.30                       # [m]
  beta_limits: [-1.6, 0.8]          # [rad]
  gamma_limits: [-1.2, 1.2]         # [rad]
legs:
  # insertion: alpha joint in the body frame [m]; azimuth: coxa direction at alpha = 0,
  # from the body's forward axis [deg]; alpha: + = protraction (foot forward) [rad].
  L1: {insertion: [0.30, 0.07, 0.0], azimuth_deg: 80, alpha_limits: [-0.6, 1.4]}
  L2: {insertion: [0.00, 0.07, 0.0], azimuth_deg: 90, alpha_limits: [-1.0, 1.0]}
  L3: {insertion: [-0.30, 0.07, 0.0], azimuth_deg: 115, alpha_limits: [-1.6, 0.5]}
  R1: {insertion: [0.30, -0.07, 0.0], azimuth_deg: -80, alpha_limits: [-0.6, 1.4]}
  R2: {insertion: [0.00, -0.07, 0.0], azimuth_deg: -90, alpha_limits: [-1.0, 1.0]}
  R3: {insertion: [-0.30, -0.07, 0.0], azimuth_deg: -115, alpha_limits: [-1.6, 0.5]}
