# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-6204.yaml
name: A-6204
description: "Robustness episode A-6204: start same_step, ground compliant"
robot: A-6204.robot.yaml
run: {duration: 30}
world:
  seed: 1117133057
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0924, L2: 0.0524, L3: -0.0276, R1: 0.0924, R2: 0.0524, R3: -0.0276}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  block_stance:
    - {leg: R1, from: 4.47, to: 5.18}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.263, yaw_rate_ref: 0.446}
    - {t: 6.01, walking_on: true, v_ref: 0.287, yaw_rate_ref: 0.385}
    - {t: 6.26, walking_on: true, v_ref: 0.312, yaw_rate_ref: 0.325}
    - {t: 6.51, walking_on: true, v_ref: 0.336, yaw_rate_ref: 0.264}
    - {t: 6.76, walking_on: true, v_ref: 0.36, yaw_rate_ref: 0.204}
    - {t: 7.01, walking_on: true, v_ref: 0.384, yaw_rate_ref: 0.143}
    - {t: 7.26, walking_on: true, v_ref: 0.409, yaw_rate_ref: 0.083}
    - {t: 7.51, walking_on: true, v_ref: 0.433, yaw_rate_ref: 0.022}
    - {t: 12.46, walking_on: true, v_ref: 0.408, yaw_rate_ref: 0.037}
    - {t: 12.71, walking_on: true, v_ref: 0.382, yaw_rate_ref: 0.053}
    - {t: 12.96, walking_on: true, v_ref: 0.357, yaw_rate_ref: 0.068}
    - {t: 13.21, walking_on: true, v_ref: 0.332, yaw_rate_ref: 0.084}
    - {t: 13.46, walking_on: true, v_ref: 0.307, yaw_rate_ref: 0.099}
    - {t: 13.71, walking_on: true, v_ref: 0.281, yaw_rate_ref: 0.114}
    - {t: 13.96, walking_on: true, v_ref: 0.256, yaw_rate_ref: 0.13}
    - {t: 14.21, walking_on: true, v_ref: 0.231, yaw_rate_ref: 0.145}
    - {t: 14.46, walking_on: true, v_ref: 0.205, yaw_rate_ref: 0.161}
    - {t: 14.71, walking_on: true, v_ref: 0.18, yaw_rate_ref: 0.176}
    - {t: 21.2, walking_on: true, v_ref: 0.066, yaw_rate_ref: 0.125}
    - {t: 25.13, walking_on: true, v_ref: 0.128, yaw_rate_ref: 0.1}
    - {t: 25.38, walking_on: true, v_ref: 0.19, yaw_rate_ref: 0.075}
    - {t: 25.63, walking_on: true, v_ref: 0.253, yaw_rate_ref: 0.05}
    - {t: 25.88, walking_on: true, v_ref: 0.315, yaw_rate_ref: 0.025}
    - {t: 26.13, walking_on: true, v_ref: 0.377, yaw_rate_ref: 0}
