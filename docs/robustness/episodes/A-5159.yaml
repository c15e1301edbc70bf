# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-5159.yaml
name: A-5159
description: "Robustness episode A-5159: start workspace, ground flat"
robot: A-5159.robot.yaml
run: {duration: 30}
world:
  seed: 946129667
  start:
    height: 0.2
    stance_width: 0.2276
    foot_x: {L1: 0.0313, L2: -0.0498, L3: -0.1827, R1: -0.0956, R2: -0.1322, R3: -0.0858}
  pull:
    - {from: 28.67, to: 29.06, velocity: [-0.013, -0.029, 0]}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.389, yaw_rate_ref: -0.443}
    - {t: 7.18, walking_on: true, v_ref: 0.5, yaw_rate_ref: 0.431}
    - {t: 12.86, walking_on: true, v_ref: 0.45, yaw_rate_ref: 0.357}
    - {t: 13.11, walking_on: true, v_ref: 0.4, yaw_rate_ref: 0.283}
    - {t: 13.36, walking_on: true, v_ref: 0.35, yaw_rate_ref: 0.209}
    - {t: 13.61, walking_on: true, v_ref: 0.299, yaw_rate_ref: 0.134}
    - {t: 13.86, walking_on: true, v_ref: 0.249, yaw_rate_ref: 0.06}
    - {t: 14.11, walking_on: true, v_ref: 0.199, yaw_rate_ref: -0.014}
    - {t: 22.07, walking_on: true, v_ref: 0.201, yaw_rate_ref: -0.013}
    - {t: 22.32, walking_on: true, v_ref: 0.202, yaw_rate_ref: -0.012}
    - {t: 22.57, walking_on: true, v_ref: 0.204, yaw_rate_ref: -0.011}
    - {t: 22.82, walking_on: true, v_ref: 0.205, yaw_rate_ref: -0.009}
    - {t: 23.07, walking_on: true, v_ref: 0.207, yaw_rate_ref: -0.008}
    - {t: 23.32, walking_on: true, v_ref: 0.208, yaw_rate_ref: -0.007}
    - {t: 23.57, walking_on: true, v_ref: 0.21, yaw_rate_ref: -0.006}
    - {t: 23.82, walking_on: true, v_ref: 0.211, yaw_rate_ref: -0.005}
    - {t: 24.07, walking_on: true, v_ref: 0.213, yaw_rate_ref: -0.003}
    - {t: 24.32, walking_on: true, v_ref: 0.214, yaw_rate_ref: -0.002}
    - {t: 24.57, walking_on: true, v_ref: 0.216, yaw_rate_ref: -0.001}
    - {t: 24.82, walking_on: true, v_ref: 0.217, yaw_rate_ref: 0}
