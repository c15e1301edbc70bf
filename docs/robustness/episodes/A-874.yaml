# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-874.yaml
name: A-874
description: "Robustness episode A-874: start workspace, ground compliant"
robot: A-874.robot.yaml
run: {duration: 30}
world:
  seed: 1570738128
  start:
    height: 0.2
    stance_width: 0.2274
    foot_x: {L1: -0.0192, L2: -0.0861, L3: -0.0881, R1: 0.0088, R2: -0.0615, R3: 0.0116}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  block_stance:
    - {leg: R2, from: 2.28, to: 4.08}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.417, yaw_rate_ref: 0.116}
    - {t: 5.59, walking_on: true, v_ref: 0.129, yaw_rate_ref: 0}
    - {t: 12.82, walking_on: true, v_ref: 0.12, yaw_rate_ref: 0.005}
    - {t: 13.07, walking_on: true, v_ref: 0.112, yaw_rate_ref: 0.01}
    - {t: 13.32, walking_on: true, v_ref: 0.103, yaw_rate_ref: 0.015}
    - {t: 13.57, walking_on: true, v_ref: 0.095, yaw_rate_ref: 0.02}
    - {t: 13.82, walking_on: true, v_ref: 0.086, yaw_rate_ref: 0.025}
    - {t: 14.07, walking_on: true, v_ref: 0.078, yaw_rate_ref: 0.03}
    - {t: 14.32, walking_on: true, v_ref: 0.069, yaw_rate_ref: 0.035}
    - {t: 14.57, walking_on: true, v_ref: 0.061, yaw_rate_ref: 0.04}
    - {t: 14.82, walking_on: true, v_ref: 0.052, yaw_rate_ref: 0.045}
    - {t: 21.58, walking_on: true, v_ref: 0.089, yaw_rate_ref: 0.007}
    - {t: 21.83, walking_on: true, v_ref: 0.126, yaw_rate_ref: -0.032}
    - {t: 22.08, walking_on: true, v_ref: 0.163, yaw_rate_ref: -0.071}
    - {t: 22.33, walking_on: true, v_ref: 0.2, yaw_rate_ref: -0.109}
    - {t: 22.58, walking_on: true, v_ref: 0.237, yaw_rate_ref: -0.148}
    - {t: 22.83, walking_on: true, v_ref: 0.274, yaw_rate_ref: -0.186}
    - {t: 28.46, walking_on: true, v_ref: 0.045, yaw_rate_ref: 0}
