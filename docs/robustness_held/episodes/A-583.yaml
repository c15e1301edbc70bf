# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-583.yaml
name: A-583
description: "Robustness episode A-583: start same_step, ground compliant"
robot: A-583.robot.yaml
run: {duration: 30}
world:
  seed: 1789393159
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0732, L2: 0.0332, L3: -0.0468, R1: 0.0732, R2: 0.0332, R3: -0.0468}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.286, yaw_rate_ref: -0.493}
