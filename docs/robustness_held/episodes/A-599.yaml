# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-599.yaml
name: A-599
description: "Robustness episode A-599: start same_step, ground compliant"
robot: A-599.robot.yaml
run: {duration: 30}
world:
  seed: 527745081
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.1177, L2: 0.0777, L3: -0.0023, R1: 0.1177, R2: 0.0777, R3: -0.0023}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.284, yaw_rate_ref: 0.441}
