# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-1274.yaml
name: A-1274
description: "Robustness episode A-1274: start uniform, ground compliant"
robot: A-1274.robot.yaml
run: {duration: 30}
world:
  seed: 293328656
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0309, L2: 0.076, L3: -0.0018, R1: 0.0636, R2: -0.0109, R3: -0.0139}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.271, yaw_rate_ref: -0.495}
