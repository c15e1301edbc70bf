# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-4463.yaml
name: A-4463
description: "Robustness episode A-4463: start same_step, ground compliant"
robot: A-4463.robot.yaml
run: {duration: 30}
world:
  seed: 1356912910
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0625, L2: 0.0225, L3: -0.0575, R1: 0.0625, R2: 0.0225, R3: -0.0575}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  block_stance:
    - {leg: L2, from: 6.49, to: 7.5}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.435, yaw_rate_ref: 0.321}
    - {t: 4.89, walking_on: true, v_ref: 0.45, yaw_rate_ref: -0.448}
    - {t: 8.93, walking_on: true, v_ref: 0.064, yaw_rate_ref: 0}
    - {t: 15.41, walking_on: true, v_ref: 0.032, yaw_rate_ref: 0.009}
    - {t: 20.77, walking_on: true, v_ref: 0.496, yaw_rate_ref: 0}
    - {t: 26.93, walking_on: true, v_ref: 0.281, yaw_rate_ref: -0.221}
