# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-9568.yaml
name: A-9568
description: "Robustness episode A-9568: start workspace, ground flat"
robot: A-9568.robot.yaml
run: {duration: 30}
world:
  seed: 1532763627
  start:
    height: 0.2
    stance_width: 0.2142
    foot_x: {L1: 0.0709, L2: 0.032, L3: -0.1764, R1: -0.0519, R2: -0.0906, R3: -0.1204}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.125, yaw_rate_ref: 0}
    - {t: 7.57, walking_on: true, v_ref: 0.115, yaw_rate_ref: -0.113}
    - {t: 11.93, walking_on: true, v_ref: 0.281, yaw_rate_ref: 0}
    - {t: 16.54, walking_on: true, v_ref: 0.191, yaw_rate_ref: -0.176}
    - {t: 20.52, walking_on: false, v_ref: 0.191, yaw_rate_ref: -0.176}
    - {t: 22.61, walking_on: true, v_ref: 0.191, yaw_rate_ref: -0.176}
