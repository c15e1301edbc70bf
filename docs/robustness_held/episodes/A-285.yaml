# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-285.yaml
name: A-285
description: "Robustness episode A-285: start workspace, ground compliant"
robot: A-285.robot.yaml
run: {duration: 30}
world:
  seed: 937830270
  start:
    height: 0.2
    stance_width: 0.228
    foot_x: {L1: 0.0408, L2: 0.0293, L3: -0.1652, R1: 0.0103, R2: 0.0406, R3: 0.0064}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.264, yaw_rate_ref: 0.497}
