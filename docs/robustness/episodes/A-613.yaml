# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-613.yaml
name: A-613
description: "Robustness episode A-613: start workspace, ground compliant"
robot: A-613.robot.yaml
run: {duration: 30}
world:
  seed: 2117904100
  start:
    height: 0.2
    stance_width: 0.2152
    foot_x: {L1: -0.0089, L2: -0.1162, L3: -0.1859, R1: -0.0389, R2: 0.0002, R3: -0.0326}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  block_stance:
    - {leg: R2, from: 2.62, to: 3.65}
supervisor:
  profile:
    - {t: 0, walking_on: false, v_ref: 0.385, yaw_rate_ref: 0.438}
    - {t: 1.22, walking_on: true, v_ref: 0.385, yaw_rate_ref: 0.438}
    - {t: 5.35, walking_on: true, v_ref: 0.389, yaw_rate_ref: -0.078}
    - {t: 13.12, walking_on: true, v_ref: 0.241, yaw_rate_ref: -0.039}
    - {t: 16.28, walking_on: true, v_ref: 0.266, yaw_rate_ref: -0.115}
    - {t: 16.53, walking_on: true, v_ref: 0.292, yaw_rate_ref: -0.192}
    - {t: 16.78, walking_on: true, v_ref: 0.317, yaw_rate_ref: -0.269}
    - {t: 17.03, walking_on: true, v_ref: 0.342, yaw_rate_ref: -0.345}
    - {t: 17.28, walking_on: true, v_ref: 0.368, yaw_rate_ref: -0.422}
    - {t: 17.53, walking_on: true, v_ref: 0.393, yaw_rate_ref: -0.498}
    - {t: 22.84, walking_on: true, v_ref: 0.227, yaw_rate_ref: 0.195}
    - {t: 26.63, walking_on: true, v_ref: 0.423, yaw_rate_ref: 0}
