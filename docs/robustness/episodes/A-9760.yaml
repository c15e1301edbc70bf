# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-9760.yaml
name: A-9760
description: "Robustness episode A-9760: start uniform, ground compliant"
robot: A-9760.robot.yaml
run: {duration: 30}
world:
  seed: 1998229213
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0878, L2: 0.0451, L3: -0.1112, R1: 0.0508, R2: 0.0233, R3: -0.01}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.036, yaw_rate_ref: -0.049}
    - {t: 4.86, walking_on: true, v_ref: 0.048, yaw_rate_ref: 0.005}
    - {t: 11.78, walking_on: true, v_ref: 0.116, yaw_rate_ref: 0.219}
    - {t: 15.5, walking_on: true, v_ref: 0.143, yaw_rate_ref: 0.199}
    - {t: 15.75, walking_on: true, v_ref: 0.17, yaw_rate_ref: 0.179}
    - {t: 16, walking_on: true, v_ref: 0.197, yaw_rate_ref: 0.159}
    - {t: 16.25, walking_on: true, v_ref: 0.224, yaw_rate_ref: 0.139}
    - {t: 16.5, walking_on: true, v_ref: 0.251, yaw_rate_ref: 0.119}
    - {t: 16.75, walking_on: true, v_ref: 0.279, yaw_rate_ref: 0.1}
    - {t: 17, walking_on: true, v_ref: 0.306, yaw_rate_ref: 0.08}
    - {t: 17.25, walking_on: true, v_ref: 0.333, yaw_rate_ref: 0.06}
    - {t: 17.5, walking_on: true, v_ref: 0.36, yaw_rate_ref: 0.04}
    - {t: 17.75, walking_on: true, v_ref: 0.387, yaw_rate_ref: 0.02}
    - {t: 18, walking_on: true, v_ref: 0.414, yaw_rate_ref: 0}
    - {t: 22.42, walking_on: true, v_ref: 0.132, yaw_rate_ref: -0.221}
    - {t: 28.92, walking_on: false, v_ref: 0.132, yaw_rate_ref: -0.221}
    - {t: 30.1, walking_on: true, v_ref: 0.132, yaw_rate_ref: -0.221}
