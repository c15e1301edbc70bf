# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-990.yaml
name: A-990
description: "Robustness episode A-990: start workspace, ground flat"
robot: A-990.robot.yaml
run: {duration: 30}
world:
  seed: 758360464
  start:
    height: 0.2
    stance_width: 0.2377
    foot_x: {L1: -0.0921, L2: -0.0272, L3: -0.1144, R1: -0.0682, R2: -0.0161, R3: -0.0808}
  block_stance:
    - {leg: L3, from: 19.23, to: 19.96}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.426, yaw_rate_ref: -0.105}
    - {t: 3.5, walking_on: true, v_ref: 0.024, yaw_rate_ref: 0}
    - {t: 9.69, walking_on: true, v_ref: 0.075, yaw_rate_ref: -0.093}
    - {t: 16.72, walking_on: true, v_ref: 0.047, yaw_rate_ref: 0}
    - {t: 23.5, walking_on: true, v_ref: 0.062, yaw_rate_ref: 0}
    - {t: 23.75, walking_on: true, v_ref: 0.078, yaw_rate_ref: 0}
    - {t: 24, walking_on: true, v_ref: 0.093, yaw_rate_ref: 0}
    - {t: 24.25, walking_on: true, v_ref: 0.109, yaw_rate_ref: 0}
    - {t: 24.5, walking_on: true, v_ref: 0.124, yaw_rate_ref: 0}
    - {t: 24.75, walking_on: true, v_ref: 0.14, yaw_rate_ref: 0}
    - {t: 25, walking_on: true, v_ref: 0.155, yaw_rate_ref: 0}
