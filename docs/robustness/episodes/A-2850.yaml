# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-2850.yaml
name: A-2850
description: "Robustness episode A-2850: start uniform, ground compliant"
robot: A-2850.robot.yaml
run: {duration: 30}
world:
  seed: 1587354928
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.006, L2: 0.0116, L3: -0.052, R1: 0.0802, R2: 0.0773, R3: -0.0632}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  block_stance:
    - {leg: L3, from: 2.15, to: 2.78}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.451, yaw_rate_ref: 0}
    - {t: 6.24, walking_on: true, v_ref: 0.408, yaw_rate_ref: 0}
    - {t: 6.49, walking_on: true, v_ref: 0.366, yaw_rate_ref: 0}
    - {t: 6.74, walking_on: true, v_ref: 0.323, yaw_rate_ref: 0}
    - {t: 6.99, walking_on: true, v_ref: 0.28, yaw_rate_ref: 0}
    - {t: 7.24, walking_on: true, v_ref: 0.237, yaw_rate_ref: 0}
    - {t: 7.49, walking_on: true, v_ref: 0.195, yaw_rate_ref: 0}
    - {t: 7.74, walking_on: true, v_ref: 0.152, yaw_rate_ref: 0}
    - {t: 7.99, walking_on: true, v_ref: 0.109, yaw_rate_ref: 0}
    - {t: 15.59, walking_on: true, v_ref: 0.353, yaw_rate_ref: -0.25}
    - {t: 19.47, walking_on: true, v_ref: 0.311, yaw_rate_ref: -0.185}
    - {t: 24.24, walking_on: true, v_ref: 0.29, yaw_rate_ref: -0.174}
    - {t: 24.49, walking_on: true, v_ref: 0.268, yaw_rate_ref: -0.163}
    - {t: 24.74, walking_on: true, v_ref: 0.247, yaw_rate_ref: -0.153}
    - {t: 24.99, walking_on: true, v_ref: 0.225, yaw_rate_ref: -0.142}
    - {t: 25.24, walking_on: true, v_ref: 0.204, yaw_rate_ref: -0.131}
    - {t: 25.49, walking_on: true, v_ref: 0.182, yaw_rate_ref: -0.12}
