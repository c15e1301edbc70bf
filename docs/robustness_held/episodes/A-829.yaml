# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-829.yaml
name: A-829
description: "Robustness episode A-829: start tripod_like, ground compliant"
robot: A-829.robot.yaml
run: {duration: 30}
world:
  seed: 1758104644
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0047, L2: 0.0447, L3: -0.1153, R1: 0.0847, R2: -0.0353, R3: -0.0353}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.264, yaw_rate_ref: -0.374}
