# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-844.yaml
name: A-844
description: "Robustness episode A-844: start same_step, ground compliant"
robot: A-844.robot.yaml
run: {duration: 30}
world:
  seed: 533511886
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0926, L2: 0.0526, L3: -0.0274, R1: 0.0926, R2: 0.0526, R3: -0.0274}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.251, yaw_rate_ref: 0.414}
