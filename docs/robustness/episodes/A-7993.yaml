# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-7993.yaml
name: A-7993
description: "Robustness episode A-7993: start tripod_like, ground flat"
robot: A-7993.robot.yaml
run: {duration: 30}
world:
  seed: 543991045
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0325, L2: 0.0725, L3: -0.0875, R1: 0.1125, R2: -0.0075, R3: -0.0075}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.185, yaw_rate_ref: 0.212}
    - {t: 7.67, walking_on: true, v_ref: 0.357, yaw_rate_ref: 0}
    - {t: 15.13, walking_on: true, v_ref: 0.35, yaw_rate_ref: -0.279}
    - {t: 19.23, walking_on: false, v_ref: 0.35, yaw_rate_ref: -0.279}
    - {t: 21.94, walking_on: true, v_ref: 0.35, yaw_rate_ref: -0.279}
