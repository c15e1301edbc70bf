# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-8262.yaml
name: A-8262
description: "Robustness episode A-8262: start uniform, ground compliant"
robot: A-8262.robot.yaml
run: {duration: 30}
world:
  seed: 319679526
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0626, L2: 0.0774, L3: -0.0703, R1: 0.0706, R2: -0.0565, R3: -0.0573}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  block_stance:
    - {leg: L1, from: 6.04, to: 7.97}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.286, yaw_rate_ref: -0.374}
    - {t: 4.39, walking_on: true, v_ref: 0.303, yaw_rate_ref: -0.332}
    - {t: 4.64, walking_on: true, v_ref: 0.321, yaw_rate_ref: -0.291}
    - {t: 4.89, walking_on: true, v_ref: 0.338, yaw_rate_ref: -0.249}
    - {t: 5.14, walking_on: true, v_ref: 0.356, yaw_rate_ref: -0.208}
    - {t: 5.39, walking_on: true, v_ref: 0.373, yaw_rate_ref: -0.166}
    - {t: 5.64, walking_on: true, v_ref: 0.391, yaw_rate_ref: -0.125}
    - {t: 5.89, walking_on: true, v_ref: 0.408, yaw_rate_ref: -0.083}
    - {t: 6.14, walking_on: true, v_ref: 0.426, yaw_rate_ref: -0.042}
    - {t: 6.39, walking_on: true, v_ref: 0.443, yaw_rate_ref: 0}
    - {t: 14.25, walking_on: true, v_ref: 0.411, yaw_rate_ref: -0.026}
    - {t: 14.5, walking_on: true, v_ref: 0.38, yaw_rate_ref: -0.052}
    - {t: 14.75, walking_on: true, v_ref: 0.348, yaw_rate_ref: -0.078}
    - {t: 15, walking_on: true, v_ref: 0.316, yaw_rate_ref: -0.104}
    - {t: 15.25, walking_on: true, v_ref: 0.285, yaw_rate_ref: -0.129}
    - {t: 15.5, walking_on: true, v_ref: 0.253, yaw_rate_ref: -0.155}
    - {t: 15.75, walking_on: true, v_ref: 0.221, yaw_rate_ref: -0.181}
    - {t: 16, walking_on: true, v_ref: 0.19, yaw_rate_ref: -0.207}
    - {t: 16.25, walking_on: true, v_ref: 0.158, yaw_rate_ref: -0.233}
    - {t: 20.71, walking_on: true, v_ref: 0.186, yaw_rate_ref: -0.199}
    - {t: 20.96, walking_on: true, v_ref: 0.214, yaw_rate_ref: -0.165}
    - {t: 21.21, walking_on: true, v_ref: 0.242, yaw_rate_ref: -0.131}
    - {t: 21.46, walking_on: true, v_ref: 0.27, yaw_rate_ref: -0.097}
    - {t: 21.71, walking_on: true, v_ref: 0.298, yaw_rate_ref: -0.063}
    - {t: 21.96, walking_on: true, v_ref: 0.326, yaw_rate_ref: -0.028}
    - {t: 22.21, walking_on: true, v_ref: 0.354, yaw_rate_ref: 0.006}
    - {t: 22.46, walking_on: true, v_ref: 0.382, yaw_rate_ref: 0.04}
    - {t: 22.71, walking_on: true, v_ref: 0.41, yaw_rate_ref: 0.074}
    - {t: 22.96, walking_on: true, v_ref: 0.438, yaw_rate_ref: 0.108}
    - {t: 27.99, walking_on: true, v_ref: 0.254, yaw_rate_ref: 0.24}
