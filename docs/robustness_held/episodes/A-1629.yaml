# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-1629.yaml
name: A-1629
description: "Robustness episode A-1629: start uniform, ground compliant"
robot: A-1629.robot.yaml
run: {duration: 30}
world:
  seed: 1789602720
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0253, L2: 0.026, L3: -0.0153, R1: -0.0309, R2: 0.0445, R3: -0.0743}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.257, yaw_rate_ref: -0.479}
