# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-8271.yaml
name: A-8271
description: "Robustness episode A-8271: start workspace, ground compliant"
robot: A-8271.robot.yaml
run: {duration: 30}
world:
  seed: 1075982120
  start:
    height: 0.2
    stance_width: 0.2381
    foot_x: {L1: -0.0784, L2: -0.0147, L3: -0.1578, R1: -0.0499, R2: 0.0089, R3: -0.0995}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.377, yaw_rate_ref: -0.389}
    - {t: 3.41, walking_on: true, v_ref: 0.249, yaw_rate_ref: -0.049}
    - {t: 9.08, walking_on: true, v_ref: 0.117, yaw_rate_ref: -0.198}
    - {t: 16.17, walking_on: true, v_ref: 0.111, yaw_rate_ref: -0.175}
    - {t: 16.42, walking_on: true, v_ref: 0.105, yaw_rate_ref: -0.151}
    - {t: 16.67, walking_on: true, v_ref: 0.099, yaw_rate_ref: -0.128}
    - {t: 16.92, walking_on: true, v_ref: 0.093, yaw_rate_ref: -0.105}
    - {t: 17.17, walking_on: true, v_ref: 0.087, yaw_rate_ref: -0.081}
    - {t: 17.42, walking_on: true, v_ref: 0.081, yaw_rate_ref: -0.058}
    - {t: 17.67, walking_on: true, v_ref: 0.074, yaw_rate_ref: -0.035}
    - {t: 17.92, walking_on: true, v_ref: 0.068, yaw_rate_ref: -0.011}
    - {t: 18.17, walking_on: true, v_ref: 0.062, yaw_rate_ref: 0.012}
    - {t: 18.42, walking_on: true, v_ref: 0.056, yaw_rate_ref: 0.035}
    - {t: 18.67, walking_on: true, v_ref: 0.05, yaw_rate_ref: 0.059}
    - {t: 18.92, walking_on: true, v_ref: 0.044, yaw_rate_ref: 0.082}
    - {t: 22.38, walking_on: true, v_ref: 0.064, yaw_rate_ref: 0.109}
    - {t: 22.63, walking_on: true, v_ref: 0.084, yaw_rate_ref: 0.135}
    - {t: 22.88, walking_on: true, v_ref: 0.104, yaw_rate_ref: 0.162}
    - {t: 23.13, walking_on: true, v_ref: 0.124, yaw_rate_ref: 0.188}
    - {t: 23.38, walking_on: true, v_ref: 0.144, yaw_rate_ref: 0.215}
    - {t: 28.63, walking_on: true, v_ref: 0.163, yaw_rate_ref: 0.185}
    - {t: 28.88, walking_on: true, v_ref: 0.183, yaw_rate_ref: 0.156}
    - {t: 29.13, walking_on: true, v_ref: 0.202, yaw_rate_ref: 0.126}
    - {t: 29.38, walking_on: true, v_ref: 0.222, yaw_rate_ref: 0.097}
    - {t: 29.63, walking_on: true, v_ref: 0.241, yaw_rate_ref: 0.067}
    - {t: 29.88, walking_on: true, v_ref: 0.261, yaw_rate_ref: 0.038}
    - {t: 30.13, walking_on: true, v_ref: 0.28, yaw_rate_ref: 0.008}
