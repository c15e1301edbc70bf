# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-8815.yaml
name: A-8815
description: "Robustness episode A-8815: start tripod_like, ground compliant"
robot: A-8815.robot.yaml
run: {duration: 30}
world:
  seed: 2064393642
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0648, L2: -0.0552, L3: -0.0552, R1: -0.0152, R2: 0.0248, R3: -0.1352}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  block_stance:
    - {leg: R3, from: 4.69, to: 6.38}
  pull:
    - {from: 12.96, to: 13.46, velocity: [0.053, 0.028, 0]}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.116, yaw_rate_ref: -0.105}
    - {t: 4.5, walking_on: true, v_ref: 0.125, yaw_rate_ref: -0.124}
    - {t: 4.75, walking_on: true, v_ref: 0.134, yaw_rate_ref: -0.143}
    - {t: 5, walking_on: true, v_ref: 0.143, yaw_rate_ref: -0.162}
    - {t: 5.25, walking_on: true, v_ref: 0.152, yaw_rate_ref: -0.181}
    - {t: 11.91, walking_on: true, v_ref: 0.182, yaw_rate_ref: -0.22}
    - {t: 12.16, walking_on: true, v_ref: 0.213, yaw_rate_ref: -0.259}
    - {t: 12.41, walking_on: true, v_ref: 0.243, yaw_rate_ref: -0.297}
    - {t: 12.66, walking_on: true, v_ref: 0.273, yaw_rate_ref: -0.336}
    - {t: 17.96, walking_on: false, v_ref: 0.273, yaw_rate_ref: -0.336}
    - {t: 19.09, walking_on: true, v_ref: 0.273, yaw_rate_ref: -0.336}
    - {t: 24.3, walking_on: true, v_ref: 0.281, yaw_rate_ref: -0.21}
    - {t: 24.55, walking_on: true, v_ref: 0.289, yaw_rate_ref: -0.084}
    - {t: 24.8, walking_on: true, v_ref: 0.296, yaw_rate_ref: 0.041}
    - {t: 25.05, walking_on: true, v_ref: 0.304, yaw_rate_ref: 0.167}
    - {t: 25.3, walking_on: true, v_ref: 0.312, yaw_rate_ref: 0.293}
