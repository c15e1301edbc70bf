# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-9164.yaml
name: A-9164
description: "Robustness episode A-9164: start workspace, ground compliant"
robot: A-9164.robot.yaml
run: {duration: 30}
world:
  seed: 1237047259
  start:
    height: 0.2
    stance_width: 0.2448
    foot_x: {L1: -0.0864, L2: -0.0762, L3: -0.1759, R1: -0.0918, R2: -0.0975, R3: -0.0433}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.025, yaw_rate_ref: 0}
    - {t: 3.74, walking_on: true, v_ref: 0.105, yaw_rate_ref: 0}
    - {t: 8.41, walking_on: true, v_ref: 0.153, yaw_rate_ref: 0.019}
    - {t: 8.66, walking_on: true, v_ref: 0.201, yaw_rate_ref: 0.038}
    - {t: 8.91, walking_on: true, v_ref: 0.248, yaw_rate_ref: 0.057}
    - {t: 9.16, walking_on: true, v_ref: 0.296, yaw_rate_ref: 0.076}
    - {t: 9.41, walking_on: true, v_ref: 0.344, yaw_rate_ref: 0.095}
    - {t: 9.66, walking_on: true, v_ref: 0.391, yaw_rate_ref: 0.114}
    - {t: 9.91, walking_on: true, v_ref: 0.439, yaw_rate_ref: 0.133}
    - {t: 10.16, walking_on: true, v_ref: 0.487, yaw_rate_ref: 0.152}
    - {t: 15.36, walking_on: true, v_ref: 0.486, yaw_rate_ref: 0.142}
    - {t: 15.61, walking_on: true, v_ref: 0.486, yaw_rate_ref: 0.133}
    - {t: 15.86, walking_on: true, v_ref: 0.485, yaw_rate_ref: 0.123}
    - {t: 16.11, walking_on: true, v_ref: 0.484, yaw_rate_ref: 0.113}
    - {t: 16.36, walking_on: true, v_ref: 0.483, yaw_rate_ref: 0.103}
    - {t: 16.61, walking_on: true, v_ref: 0.483, yaw_rate_ref: 0.094}
    - {t: 16.86, walking_on: true, v_ref: 0.482, yaw_rate_ref: 0.084}
    - {t: 17.11, walking_on: true, v_ref: 0.481, yaw_rate_ref: 0.074}
    - {t: 17.36, walking_on: true, v_ref: 0.48, yaw_rate_ref: 0.064}
    - {t: 17.61, walking_on: true, v_ref: 0.48, yaw_rate_ref: 0.055}
    - {t: 17.86, walking_on: true, v_ref: 0.479, yaw_rate_ref: 0.045}
    - {t: 21.79, walking_on: true, v_ref: 0.173, yaw_rate_ref: 0.088}
