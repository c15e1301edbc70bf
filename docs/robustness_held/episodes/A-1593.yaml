# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-1593.yaml
name: A-1593
description: "Robustness episode A-1593: start uniform, ground compliant"
robot: A-1593.robot.yaml
run: {duration: 30}
world:
  seed: 1636786808
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: -0.0087, L2: -0.0262, L3: -0.0146, R1: 0.0736, R2: 0.026, R3: -0.0583}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.243, yaw_rate_ref: -0.479}
