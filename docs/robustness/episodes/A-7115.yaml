# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-7115.yaml
name: A-7115
description: "Robustness episode A-7115: start uniform, ground compliant"
robot: A-7115.robot.yaml
run: {duration: 30}
world:
  seed: 355957356
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0625, L2: 0.0216, L3: -0.0864, R1: -0.0251, R2: 0.02, R3: -0.085}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: false, v_ref: 0.241, yaw_rate_ref: 0.345}
    - {t: 1.72, walking_on: true, v_ref: 0.241, yaw_rate_ref: 0.345}
    - {t: 7.63, walking_on: true, v_ref: 0.239, yaw_rate_ref: 0.314}
    - {t: 7.88, walking_on: true, v_ref: 0.236, yaw_rate_ref: 0.282}
    - {t: 8.13, walking_on: true, v_ref: 0.234, yaw_rate_ref: 0.251}
    - {t: 8.38, walking_on: true, v_ref: 0.232, yaw_rate_ref: 0.22}
    - {t: 8.63, walking_on: true, v_ref: 0.229, yaw_rate_ref: 0.188}
    - {t: 8.88, walking_on: true, v_ref: 0.227, yaw_rate_ref: 0.157}
    - {t: 9.13, walking_on: true, v_ref: 0.224, yaw_rate_ref: 0.125}
    - {t: 9.38, walking_on: true, v_ref: 0.222, yaw_rate_ref: 0.094}
    - {t: 9.63, walking_on: true, v_ref: 0.22, yaw_rate_ref: 0.063}
    - {t: 9.88, walking_on: true, v_ref: 0.217, yaw_rate_ref: 0.031}
    - {t: 10.13, walking_on: true, v_ref: 0.215, yaw_rate_ref: 0}
    - {t: 15.96, walking_on: true, v_ref: 0.311, yaw_rate_ref: 0.385}
    - {t: 23.47, walking_on: true, v_ref: 0.312, yaw_rate_ref: 0.375}
    - {t: 23.72, walking_on: true, v_ref: 0.313, yaw_rate_ref: 0.365}
    - {t: 23.97, walking_on: true, v_ref: 0.314, yaw_rate_ref: 0.355}
    - {t: 24.22, walking_on: true, v_ref: 0.315, yaw_rate_ref: 0.345}
    - {t: 24.47, walking_on: true, v_ref: 0.317, yaw_rate_ref: 0.334}
    - {t: 24.72, walking_on: true, v_ref: 0.318, yaw_rate_ref: 0.324}
    - {t: 24.97, walking_on: true, v_ref: 0.319, yaw_rate_ref: 0.314}
    - {t: 25.22, walking_on: true, v_ref: 0.32, yaw_rate_ref: 0.304}
    - {t: 25.47, walking_on: true, v_ref: 0.321, yaw_rate_ref: 0.294}
