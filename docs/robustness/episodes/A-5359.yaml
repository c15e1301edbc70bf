# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-5359.yaml
name: A-5359
description: "Robustness episode A-5359: start uniform, ground compliant"
robot: A-5359.robot.yaml
run: {duration: 30}
world:
  seed: 2126271348
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0718, L2: 0.0674, L3: -0.1094, R1: 0.0024, R2: 0.0451, R3: -0.0248}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  block_stance:
    - {leg: R2, from: 2.33, to: 4.09}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.237, yaw_rate_ref: -0.154}
    - {t: 6.53, walking_on: true, v_ref: 0.212, yaw_rate_ref: 0.419}
    - {t: 14.08, walking_on: true, v_ref: 0.225, yaw_rate_ref: 0.333}
    - {t: 14.33, walking_on: true, v_ref: 0.239, yaw_rate_ref: 0.246}
    - {t: 14.58, walking_on: true, v_ref: 0.252, yaw_rate_ref: 0.16}
    - {t: 14.83, walking_on: true, v_ref: 0.265, yaw_rate_ref: 0.073}
    - {t: 15.08, walking_on: true, v_ref: 0.279, yaw_rate_ref: -0.013}
    - {t: 15.33, walking_on: true, v_ref: 0.292, yaw_rate_ref: -0.1}
    - {t: 15.58, walking_on: true, v_ref: 0.305, yaw_rate_ref: -0.186}
    - {t: 15.83, walking_on: true, v_ref: 0.319, yaw_rate_ref: -0.273}
    - {t: 16.08, walking_on: true, v_ref: 0.332, yaw_rate_ref: -0.359}
    - {t: 20.75, walking_on: true, v_ref: 0.075, yaw_rate_ref: -0.009}
    - {t: 26.4, walking_on: true, v_ref: 0.427, yaw_rate_ref: -0.134}
