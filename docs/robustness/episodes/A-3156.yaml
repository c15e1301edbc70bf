# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-3156.yaml
name: A-3156
description: "Robustness episode A-3156: start same_step, ground compliant"
robot: A-3156.robot.yaml
run: {duration: 30}
world:
  seed: 520903800
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: -0.0303, L2: -0.0703, L3: -0.1503, R1: -0.0303, R2: -0.0703, R3: -0.1503}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  pull:
    - {from: 5.91, to: 6.26, velocity: [0.02, 0.021, 0]}
supervisor:
  profile:
    - {t: 0, walking_on: false, v_ref: 0.297, yaw_rate_ref: -0.234}
    - {t: 2.2, walking_on: true, v_ref: 0.297, yaw_rate_ref: -0.234}
    - {t: 6.46, walking_on: true, v_ref: 0.244, yaw_rate_ref: 0.032}
    - {t: 10.49, walking_on: true, v_ref: 0.223, yaw_rate_ref: 0.03}
    - {t: 10.74, walking_on: true, v_ref: 0.203, yaw_rate_ref: 0.028}
    - {t: 10.99, walking_on: true, v_ref: 0.182, yaw_rate_ref: 0.025}
    - {t: 11.24, walking_on: true, v_ref: 0.162, yaw_rate_ref: 0.023}
    - {t: 11.49, walking_on: true, v_ref: 0.141, yaw_rate_ref: 0.021}
    - {t: 11.74, walking_on: true, v_ref: 0.12, yaw_rate_ref: 0.019}
    - {t: 11.99, walking_on: true, v_ref: 0.1, yaw_rate_ref: 0.017}
    - {t: 12.24, walking_on: true, v_ref: 0.079, yaw_rate_ref: 0.014}
    - {t: 12.49, walking_on: true, v_ref: 0.059, yaw_rate_ref: 0.012}
    - {t: 12.74, walking_on: true, v_ref: 0.038, yaw_rate_ref: 0.01}
    - {t: 17.93, walking_on: true, v_ref: 0.319, yaw_rate_ref: -0.118}
    - {t: 23.24, walking_on: true, v_ref: 0.282, yaw_rate_ref: 0}
