# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-601.yaml
name: A-601
description: "Robustness episode A-601: start uniform, ground compliant"
robot: A-601.robot.yaml
run: {duration: 30}
world:
  seed: 1423275656
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0398, L2: -0.0434, L3: -0.1474, R1: 0.0557, R2: -0.0296, R3: -0.1325}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.292, yaw_rate_ref: 0.468}
