# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-8225.yaml
name: A-8225
description: "Robustness episode A-8225: start workspace, ground flat"
robot: A-8225.robot.yaml
run: {duration: 30}
world:
  seed: 1799146107
  start:
    height: 0.2
    stance_width: 0.2219
    foot_x: {L1: -0.084, L2: -0.033, L3: -0.0844, R1: -0.0846, R2: 0.0099, R3: -0.0313}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.486, yaw_rate_ref: -0.087}
    - {t: 7.58, walking_on: true, v_ref: 0.413, yaw_rate_ref: 0}
    - {t: 13.97, walking_on: true, v_ref: 0.475, yaw_rate_ref: 0.041}
    - {t: 20.88, walking_on: true, v_ref: 0.392, yaw_rate_ref: -0.133}
    - {t: 28.43, walking_on: true, v_ref: 0.373, yaw_rate_ref: -0.128}
    - {t: 28.68, walking_on: true, v_ref: 0.354, yaw_rate_ref: -0.123}
    - {t: 28.93, walking_on: true, v_ref: 0.336, yaw_rate_ref: -0.118}
    - {t: 29.18, walking_on: true, v_ref: 0.317, yaw_rate_ref: -0.112}
    - {t: 29.43, walking_on: true, v_ref: 0.298, yaw_rate_ref: -0.107}
    - {t: 29.68, walking_on: true, v_ref: 0.279, yaw_rate_ref: -0.102}
    - {t: 29.93, walking_on: true, v_ref: 0.26, yaw_rate_ref: -0.097}
    - {t: 30.18, walking_on: true, v_ref: 0.241, yaw_rate_ref: -0.092}
    - {t: 30.43, walking_on: true, v_ref: 0.223, yaw_rate_ref: -0.087}
    - {t: 30.68, walking_on: true, v_ref: 0.204, yaw_rate_ref: -0.081}
    - {t: 30.93, walking_on: true, v_ref: 0.185, yaw_rate_ref: -0.076}
    - {t: 31.18, walking_on: true, v_ref: 0.166, yaw_rate_ref: -0.071}
