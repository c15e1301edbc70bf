# The stick insect grown by 20 %: every leg segment and the body are 1.2 times as long as
# in stick_insect.yaml, and every joint axis is tilted by a small fixed error (up to 2 deg
# about each axis, drawn once with seed 1998 and written down here, so runs are
# reproducible). The controller is not told (Cruse et al. 1998: the same controller walks
# with a changed geometry; docs/model.md "Geometry": a grown insect is a config change).
# Body frame: x forward, y left, z up, origin at the height of the leg insertions.
name: stick_insect_long_axis_error
body:
  centre_of_mass: [0.0, 0.0, 0.0]   # [m]
  mass: 12.0                        # [kg]
  length: 1.116                     # 1.2 x 0.93 [m]
  width: 0.168                      # 1.2 x 0.14 [m]
  rest_height: 0.06                 # 1.2 x 0.05 [m]
leg_defaults:
  coxa: 0.036                       # 1.2 x 0.03 [m]
  femur: 0.312                      # 1.2 x 0.26 [m]
  tibia: 0.36                       # 1.2 x 0.30 [m]
  beta_limits: [-1.6, 0.8]          # [rad]
  gamma_limits: [-1.2, 1.2]         # [rad]
legs:
  # insertion 1.2 x that of stick_insect.yaml [m]; azimuth [deg]; alpha limits [rad];
  # axis_error_deg: [roll, pitch, yaw] of the alpha, beta and gamma axes [deg].
  L1: {insertion: [0.36, 0.084, 0.0], azimuth_deg: 80, alpha_limits: [-0.6, 1.4],
       axis_error_deg: [[0.4, -1.5, 1.0], [-1.6, 1.2, -0.8], [-1.1, -0.5, 1.0]]}
  L2: {insertion: [0.00, 0.084, 0.0], azimuth_deg: 90, alpha_limits: [-1.0, 1.0],
       axis_error_deg: [[1.4, 1.7, 0.2], [-1.2, -0.9, -1.9], [0.2, -0.5, 2.0]]}
  L3: {insertion: [-0.36, 0.084, 0.0], azimuth_deg: 115, alpha_limits: [-1.6, 0.5],
       axis_error_deg: [[0.5, 0.8, 0.3], [-0.4, -1.7, 1.7], [-0.6, -0.1, 1.0]]}
  R1: {insertion: [0.36, -0.084, 0.0], azimuth_deg: -80, alpha_limits: [-0.6, 1.4],
       axis_error_deg: [[-0.4, -1.5, 1.3], [0.5, 1.3, 0.2], [0.0, 0.8, -1.5]]}
  R2: {insertion: [0.00, -0.084, 0.0], azimuth_deg: -90, alpha_limits: [-1.0, 1.0],
       axis_error_deg: [[-1.8, -0.8, -1.8], [-0.5, -0.6, 0.4], [-1.8, 0.7, -0.3]]}
  R3: {insertion: [-0.36, -0.084, 0.0], azimuth_deg: -115, alpha_limits: [-1.6, 0.5],
       axis_error_deg: [[-0.2, 1.4, 1.3], [1.6, 0.9, 0.5], [0.9, 1.8, 1.2]]}
