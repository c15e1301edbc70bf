# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-1942.yaml
name: A-1942
description: "Robustness episode A-1942: start workspace, ground compliant"
robot: A-1942.robot.yaml
run: {duration: 30}
world:
  seed: 1287636987
  start:
    height: 0.2
    stance_width: 0.2503
    foot_x: {L1: -0.094, L2: 0.0069, L3: -0.1133, R1: -0.0798, R2: 0.0907, R3: -0.1243}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  block_stance:
    - {leg: L1, from: 23.42, to: 25.34}
  pull:
    - {from: 23.81, to: 24.4, velocity: [0.03, -0.01, 0]}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.492, yaw_rate_ref: -0.333}
    - {t: 6.3, walking_on: true, v_ref: 0.479, yaw_rate_ref: -0.265}
    - {t: 6.55, walking_on: true, v_ref: 0.465, yaw_rate_ref: -0.197}
    - {t: 6.8, walking_on: true, v_ref: 0.452, yaw_rate_ref: -0.129}
    - {t: 7.05, walking_on: true, v_ref: 0.438, yaw_rate_ref: -0.061}
    - {t: 7.3, walking_on: true, v_ref: 0.425, yaw_rate_ref: 0.007}
    - {t: 7.55, walking_on: true, v_ref: 0.411, yaw_rate_ref: 0.074}
    - {t: 7.8, walking_on: true, v_ref: 0.397, yaw_rate_ref: 0.142}
    - {t: 8.05, walking_on: true, v_ref: 0.384, yaw_rate_ref: 0.21}
    - {t: 8.3, walking_on: true, v_ref: 0.371, yaw_rate_ref: 0.278}
    - {t: 8.55, walking_on: true, v_ref: 0.357, yaw_rate_ref: 0.346}
    - {t: 12.84, walking_on: true, v_ref: 0.327, yaw_rate_ref: 0.277}
    - {t: 13.09, walking_on: true, v_ref: 0.297, yaw_rate_ref: 0.209}
    - {t: 13.34, walking_on: true, v_ref: 0.266, yaw_rate_ref: 0.14}
    - {t: 13.59, walking_on: true, v_ref: 0.236, yaw_rate_ref: 0.071}
    - {t: 17, walking_on: true, v_ref: 0.215, yaw_rate_ref: 0.076}
    - {t: 17.25, walking_on: true, v_ref: 0.194, yaw_rate_ref: 0.082}
    - {t: 17.5, walking_on: true, v_ref: 0.173, yaw_rate_ref: 0.087}
    - {t: 17.75, walking_on: true, v_ref: 0.153, yaw_rate_ref: 0.093}
    - {t: 18, walking_on: true, v_ref: 0.132, yaw_rate_ref: 0.098}
    - {t: 18.25, walking_on: true, v_ref: 0.111, yaw_rate_ref: 0.104}
    - {t: 18.5, walking_on: true, v_ref: 0.09, yaw_rate_ref: 0.109}
    - {t: 24.21, walking_on: true, v_ref: 0.401, yaw_rate_ref: -0.473}
    - {t: 28.28, walking_on: true, v_ref: 0.473, yaw_rate_ref: 0.342}
