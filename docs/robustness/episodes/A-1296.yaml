# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-1296.yaml
name: A-1296
description: "Robustness episode A-1296: start uniform, ground compliant"
robot: A-1296.robot.yaml
run: {duration: 30}
world:
  seed: 395000263
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.1055, L2: 0.056, L3: -0.0905, R1: 0.0766, R2: 0.0238, R3: -0.0142}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  block_stance:
    - {leg: R2, from: 2.55, to: 3.38}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.202, yaw_rate_ref: 0}
    - {t: 3.47, walking_on: true, v_ref: 0.407, yaw_rate_ref: 0}
    - {t: 6.7, walking_on: true, v_ref: 0.115, yaw_rate_ref: -0.015}
    - {t: 13.46, walking_on: true, v_ref: 0.245, yaw_rate_ref: -0.002}
    - {t: 19.03, walking_on: true, v_ref: 0.271, yaw_rate_ref: -0.038}
    - {t: 19.28, walking_on: true, v_ref: 0.298, yaw_rate_ref: -0.075}
    - {t: 19.53, walking_on: true, v_ref: 0.324, yaw_rate_ref: -0.111}
    - {t: 19.78, walking_on: true, v_ref: 0.351, yaw_rate_ref: -0.147}
    - {t: 20.03, walking_on: true, v_ref: 0.377, yaw_rate_ref: -0.184}
    - {t: 20.28, walking_on: true, v_ref: 0.404, yaw_rate_ref: -0.22}
    - {t: 20.53, walking_on: true, v_ref: 0.43, yaw_rate_ref: -0.256}
    - {t: 20.78, walking_on: true, v_ref: 0.457, yaw_rate_ref: -0.293}
    - {t: 21.03, walking_on: true, v_ref: 0.483, yaw_rate_ref: -0.329}
    - {t: 26.58, walking_on: true, v_ref: 0.483, yaw_rate_ref: -0.282}
    - {t: 26.83, walking_on: true, v_ref: 0.484, yaw_rate_ref: -0.235}
    - {t: 27.08, walking_on: true, v_ref: 0.484, yaw_rate_ref: -0.188}
    - {t: 27.33, walking_on: true, v_ref: 0.485, yaw_rate_ref: -0.141}
    - {t: 27.58, walking_on: true, v_ref: 0.485, yaw_rate_ref: -0.094}
    - {t: 27.83, walking_on: true, v_ref: 0.485, yaw_rate_ref: -0.047}
    - {t: 28.08, walking_on: true, v_ref: 0.486, yaw_rate_ref: 0}
    - {t: 28.33, walking_on: true, v_ref: 0.486, yaw_rate_ref: 0.047}
