# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-3953.yaml
name: A-3953
description: "Robustness episode A-3953: start workspace, ground flat"
robot: A-3953.robot.yaml
run: {duration: 30}
world:
  seed: 781149380
  start:
    height: 0.2
    stance_width: 0.2152
    foot_x: {L1: -0.0893, L2: 0.0085, L3: -0.037, R1: -0.0838, R2: 0.0885, R3: -0.1167}
  block_stance:
    - {leg: R1, from: 25.86, to: 27.79}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.463, yaw_rate_ref: -0.027}
    - {t: 5.98, walking_on: true, v_ref: 0.127, yaw_rate_ref: 0}
    - {t: 9.72, walking_on: true, v_ref: 0.129, yaw_rate_ref: -0.02}
    - {t: 9.97, walking_on: true, v_ref: 0.132, yaw_rate_ref: -0.041}
    - {t: 10.22, walking_on: true, v_ref: 0.134, yaw_rate_ref: -0.061}
    - {t: 10.47, walking_on: true, v_ref: 0.136, yaw_rate_ref: -0.081}
    - {t: 10.72, walking_on: true, v_ref: 0.139, yaw_rate_ref: -0.102}
    - {t: 10.97, walking_on: true, v_ref: 0.141, yaw_rate_ref: -0.122}
    - {t: 11.22, walking_on: true, v_ref: 0.143, yaw_rate_ref: -0.142}
    - {t: 11.47, walking_on: true, v_ref: 0.145, yaw_rate_ref: -0.162}
    - {t: 11.72, walking_on: true, v_ref: 0.148, yaw_rate_ref: -0.183}
    - {t: 11.97, walking_on: true, v_ref: 0.15, yaw_rate_ref: -0.203}
    - {t: 16.9, walking_on: true, v_ref: 0.174, yaw_rate_ref: -0.168}
    - {t: 17.15, walking_on: true, v_ref: 0.197, yaw_rate_ref: -0.133}
    - {t: 17.4, walking_on: true, v_ref: 0.221, yaw_rate_ref: -0.098}
    - {t: 17.65, walking_on: true, v_ref: 0.244, yaw_rate_ref: -0.063}
    - {t: 17.9, walking_on: true, v_ref: 0.268, yaw_rate_ref: -0.028}
    - {t: 18.15, walking_on: true, v_ref: 0.291, yaw_rate_ref: 0.006}
    - {t: 18.4, walking_on: true, v_ref: 0.315, yaw_rate_ref: 0.041}
    - {t: 18.65, walking_on: true, v_ref: 0.338, yaw_rate_ref: 0.076}
    - {t: 18.9, walking_on: true, v_ref: 0.362, yaw_rate_ref: 0.111}
    - {t: 19.15, walking_on: true, v_ref: 0.385, yaw_rate_ref: 0.146}
    - {t: 19.4, walking_on: true, v_ref: 0.409, yaw_rate_ref: 0.181}
    - {t: 26.47, walking_on: true, v_ref: 0.308, yaw_rate_ref: -0.146}
