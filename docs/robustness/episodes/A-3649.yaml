# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-3649.yaml
name: A-3649
description: "Robustness episode A-3649: start workspace, ground compliant"
robot: A-3649.robot.yaml
run: {duration: 30}
world:
  seed: 1158359357
  start:
    height: 0.2
    stance_width: 0.2504
    foot_x: {L1: -0.0319, L2: -0.131, L3: -0.011, R1: 0.0616, R2: 0.0508, R3: -0.1744}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  pull:
    - {from: 21.75, to: 22.29, velocity: [0.004, -0.043, 0]}
supervisor:
  profile:
    - {t: 0, walking_on: false, v_ref: 0.273, yaw_rate_ref: -0.373}
    - {t: 1.56, walking_on: true, v_ref: 0.273, yaw_rate_ref: -0.373}
    - {t: 7.51, walking_on: true, v_ref: 0.474, yaw_rate_ref: 0}
    - {t: 13.89, walking_on: true, v_ref: 0.399, yaw_rate_ref: -0.004}
    - {t: 14.14, walking_on: true, v_ref: 0.325, yaw_rate_ref: -0.008}
    - {t: 14.39, walking_on: true, v_ref: 0.251, yaw_rate_ref: -0.012}
    - {t: 14.64, walking_on: true, v_ref: 0.176, yaw_rate_ref: -0.015}
    - {t: 14.89, walking_on: true, v_ref: 0.101, yaw_rate_ref: -0.019}
    - {t: 15.14, walking_on: true, v_ref: 0.027, yaw_rate_ref: -0.023}
    - {t: 21.04, walking_on: true, v_ref: 0.043, yaw_rate_ref: -0.046}
    - {t: 21.29, walking_on: true, v_ref: 0.059, yaw_rate_ref: -0.068}
    - {t: 21.54, walking_on: true, v_ref: 0.075, yaw_rate_ref: -0.091}
    - {t: 21.79, walking_on: true, v_ref: 0.09, yaw_rate_ref: -0.113}
    - {t: 22.04, walking_on: true, v_ref: 0.106, yaw_rate_ref: -0.136}
    - {t: 22.29, walking_on: true, v_ref: 0.122, yaw_rate_ref: -0.158}
    - {t: 22.54, walking_on: true, v_ref: 0.138, yaw_rate_ref: -0.181}
    - {t: 28.6, walking_on: true, v_ref: 0.206, yaw_rate_ref: -0.145}
    - {t: 28.85, walking_on: true, v_ref: 0.273, yaw_rate_ref: -0.109}
    - {t: 29.1, walking_on: true, v_ref: 0.341, yaw_rate_ref: -0.072}
    - {t: 29.35, walking_on: true, v_ref: 0.408, yaw_rate_ref: -0.036}
    - {t: 29.6, walking_on: true, v_ref: 0.476, yaw_rate_ref: 0}
