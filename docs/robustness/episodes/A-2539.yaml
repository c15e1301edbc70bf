# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-2539.yaml
name: A-2539
description: "Robustness episode A-2539: start workspace, ground flat"
robot: A-2539.robot.yaml
run: {duration: 30}
world:
  seed: 930247736
  start:
    height: 0.2
    stance_width: 0.2278
    foot_x: {L1: 0.0253, L2: 0.039, L3: -0.0344, R1: 0.0131, R2: -0.1342, R3: -0.1617}
  block_stance:
    - {leg: L3, from: 2.05, to: 3.49}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.187, yaw_rate_ref: -0.314}
    - {t: 5.28, walking_on: false, v_ref: 0.187, yaw_rate_ref: -0.314}
    - {t: 6.47, walking_on: true, v_ref: 0.187, yaw_rate_ref: -0.314}
    - {t: 14.29, walking_on: true, v_ref: 0.177, yaw_rate_ref: -0.283}
    - {t: 14.54, walking_on: true, v_ref: 0.167, yaw_rate_ref: -0.251}
    - {t: 14.79, walking_on: true, v_ref: 0.156, yaw_rate_ref: -0.22}
    - {t: 15.04, walking_on: true, v_ref: 0.146, yaw_rate_ref: -0.188}
    - {t: 15.29, walking_on: true, v_ref: 0.136, yaw_rate_ref: -0.157}
    - {t: 15.54, walking_on: true, v_ref: 0.126, yaw_rate_ref: -0.126}
    - {t: 15.79, walking_on: true, v_ref: 0.116, yaw_rate_ref: -0.094}
    - {t: 16.04, walking_on: true, v_ref: 0.105, yaw_rate_ref: -0.063}
    - {t: 16.29, walking_on: true, v_ref: 0.095, yaw_rate_ref: -0.031}
    - {t: 16.54, walking_on: true, v_ref: 0.085, yaw_rate_ref: 0}
    - {t: 23.35, walking_on: false, v_ref: 0.085, yaw_rate_ref: 0}
    - {t: 25.25, walking_on: true, v_ref: 0.085, yaw_rate_ref: 0}
