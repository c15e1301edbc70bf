# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-7798.yaml
name: A-7798
description: "Robustness episode A-7798: start same_step, ground compliant"
robot: A-7798.robot.yaml
run: {duration: 30}
world:
  seed: 1226082988
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.112, L2: 0.072, L3: -0.008, R1: 0.112, R2: 0.072, R3: -0.008}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  pull:
    - {from: 22.94, to: 23.71, velocity: [-0.007, 0.029, 0]}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.212, yaw_rate_ref: -0.115}
    - {t: 6.13, walking_on: false, v_ref: 0.212, yaw_rate_ref: -0.115}
    - {t: 8.07, walking_on: true, v_ref: 0.212, yaw_rate_ref: -0.115}
    - {t: 11.37, walking_on: true, v_ref: 0.205, yaw_rate_ref: -0.054}
    - {t: 11.62, walking_on: true, v_ref: 0.198, yaw_rate_ref: 0.008}
    - {t: 11.87, walking_on: true, v_ref: 0.192, yaw_rate_ref: 0.069}
    - {t: 12.12, walking_on: true, v_ref: 0.185, yaw_rate_ref: 0.131}
    - {t: 12.37, walking_on: true, v_ref: 0.178, yaw_rate_ref: 0.192}
    - {t: 15.78, walking_on: true, v_ref: 0.392, yaw_rate_ref: -0.088}
    - {t: 19.49, walking_on: false, v_ref: 0.392, yaw_rate_ref: -0.088}
    - {t: 21.09, walking_on: true, v_ref: 0.392, yaw_rate_ref: -0.088}
    - {t: 25.22, walking_on: true, v_ref: 0.298, yaw_rate_ref: -0.335}
