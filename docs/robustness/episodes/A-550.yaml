# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-550.yaml
name: A-550
description: "Robustness episode A-550: start workspace, ground compliant"
robot: A-550.robot.yaml
run: {duration: 30}
world:
  seed: 2128276550
  start:
    height: 0.2
    stance_width: 0.2249
    foot_x: {L1: -0.063, L2: 0.0229, L3: -0.0034, R1: -0.0934, R2: -0.0671, R3: -0.1932}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.391, yaw_rate_ref: 0}
    - {t: 4.49, walking_on: true, v_ref: 0.206, yaw_rate_ref: -0.057}
    - {t: 10.01, walking_on: true, v_ref: 0.471, yaw_rate_ref: 0.285}
    - {t: 17.04, walking_on: true, v_ref: 0.443, yaw_rate_ref: 0.247}
    - {t: 24.1, walking_on: true, v_ref: 0.412, yaw_rate_ref: 0.222}
    - {t: 24.35, walking_on: true, v_ref: 0.38, yaw_rate_ref: 0.198}
    - {t: 24.6, walking_on: true, v_ref: 0.349, yaw_rate_ref: 0.173}
    - {t: 24.85, walking_on: true, v_ref: 0.317, yaw_rate_ref: 0.148}
    - {t: 25.1, walking_on: true, v_ref: 0.286, yaw_rate_ref: 0.124}
    - {t: 25.35, walking_on: true, v_ref: 0.255, yaw_rate_ref: 0.099}
    - {t: 25.6, walking_on: true, v_ref: 0.223, yaw_rate_ref: 0.074}
    - {t: 25.85, walking_on: true, v_ref: 0.192, yaw_rate_ref: 0.049}
    - {t: 26.1, walking_on: true, v_ref: 0.16, yaw_rate_ref: 0.025}
    - {t: 26.35, walking_on: true, v_ref: 0.129, yaw_rate_ref: 0}
