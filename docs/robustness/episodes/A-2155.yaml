# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-2155.yaml
name: A-2155
description: "Robustness episode A-2155: start tripod_like, ground compliant"
robot: A-2155.robot.yaml
run: {duration: 30}
world:
  seed: 941866081
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0693, L2: -0.0507, L3: -0.0507, R1: -0.0107, R2: 0.0293, R3: -0.1307}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  pull:
    - {from: 9.94, to: 10.83, velocity: [0.005, 0.072, 0]}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.292, yaw_rate_ref: 0}
    - {t: 6.89, walking_on: true, v_ref: 0.259, yaw_rate_ref: 0.013}
    - {t: 7.14, walking_on: true, v_ref: 0.225, yaw_rate_ref: 0.027}
    - {t: 7.39, walking_on: true, v_ref: 0.192, yaw_rate_ref: 0.04}
    - {t: 7.64, walking_on: true, v_ref: 0.159, yaw_rate_ref: 0.053}
    - {t: 7.89, walking_on: true, v_ref: 0.126, yaw_rate_ref: 0.066}
    - {t: 8.14, walking_on: true, v_ref: 0.092, yaw_rate_ref: 0.08}
    - {t: 8.39, walking_on: true, v_ref: 0.059, yaw_rate_ref: 0.093}
    - {t: 11.83, walking_on: true, v_ref: 0.093, yaw_rate_ref: 0.08}
    - {t: 12.08, walking_on: true, v_ref: 0.128, yaw_rate_ref: 0.066}
    - {t: 12.33, walking_on: true, v_ref: 0.162, yaw_rate_ref: 0.053}
    - {t: 12.58, walking_on: true, v_ref: 0.196, yaw_rate_ref: 0.04}
    - {t: 12.83, walking_on: true, v_ref: 0.23, yaw_rate_ref: 0.027}
    - {t: 13.08, walking_on: true, v_ref: 0.265, yaw_rate_ref: 0.013}
    - {t: 13.33, walking_on: true, v_ref: 0.299, yaw_rate_ref: 0}
    - {t: 18.42, walking_on: true, v_ref: 0.283, yaw_rate_ref: 0.017}
    - {t: 18.67, walking_on: true, v_ref: 0.266, yaw_rate_ref: 0.034}
    - {t: 18.92, walking_on: true, v_ref: 0.25, yaw_rate_ref: 0.05}
    - {t: 19.17, walking_on: true, v_ref: 0.233, yaw_rate_ref: 0.067}
    - {t: 19.42, walking_on: true, v_ref: 0.217, yaw_rate_ref: 0.084}
    - {t: 19.67, walking_on: true, v_ref: 0.2, yaw_rate_ref: 0.101}
    - {t: 19.92, walking_on: true, v_ref: 0.184, yaw_rate_ref: 0.117}
    - {t: 20.17, walking_on: true, v_ref: 0.167, yaw_rate_ref: 0.134}
    - {t: 20.42, walking_on: true, v_ref: 0.151, yaw_rate_ref: 0.151}
    - {t: 26.22, walking_on: true, v_ref: 0.317, yaw_rate_ref: -0.166}
