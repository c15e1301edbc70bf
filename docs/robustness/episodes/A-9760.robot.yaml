# The robot of a robustness episode: L1's segments changed (the controller is not told).
name: stick_insect_L1_changed
body:
  centre_of_mass: [0.0, 0.0, 0.0]
  mass: 12.0
  length: 0.93
  width: 0.14
  rest_height: 0.05
leg_defaults:
  coxa: 0.03
  femur: 0.26
  tibia: 0.30
  beta_limits: [-1.6, 0.8]
  gamma_limits: [-1.2, 1.2]
legs:
  L1: {insertion: [0.30, 0.07, 0.0], azimuth_deg: 80, alpha_limits: [-0.6, 1.4], coxa: 0.0353, femur: 0.2116, tibia: 0.3585}
  L2: {insertion: [0.00, 0.07, 0.0], azimuth_deg: 90, alpha_limits: [-1.0, 1.0]}
  L3: {insertion: [-0.30, 0.07, 0.0], azimuth_deg: 115, alpha_limits: [-1.6, 0.5]}
  R1: {insertion: [0.30, -0.07, 0.0], azimuth_deg: -80, alpha_limits: [-0.6, 1.4]}
  R2: {insertion: [0.00, -0.07, 0.0], azimuth_deg: -90, alpha_limits: [-1.0, 1.0]}
  R3: {insertion: [-0.30, -0.07, 0.0], azimuth_deg: -115, alpha_limits: [-1.6, 0.5]}
