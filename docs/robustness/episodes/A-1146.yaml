# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-1146.yaml
name: A-1146
description: "Robustness episode A-1146: start tripod_like, ground compliant"
robot: A-1146.robot.yaml
run: {duration: 30}
world:
  seed: 1825472981
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: -0.0395, L2: 0.0005, L3: -0.1595, R1: 0.0405, R2: -0.0795, R3: -0.0795}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.198, yaw_rate_ref: -0.266}
    - {t: 4.24, walking_on: true, v_ref: 0.201, yaw_rate_ref: -0.286}
    - {t: 4.49, walking_on: true, v_ref: 0.205, yaw_rate_ref: -0.306}
    - {t: 4.74, walking_on: true, v_ref: 0.208, yaw_rate_ref: -0.326}
    - {t: 4.99, walking_on: true, v_ref: 0.211, yaw_rate_ref: -0.347}
    - {t: 5.24, walking_on: true, v_ref: 0.214, yaw_rate_ref: -0.367}
    - {t: 5.49, walking_on: true, v_ref: 0.218, yaw_rate_ref: -0.387}
    - {t: 5.74, walking_on: true, v_ref: 0.221, yaw_rate_ref: -0.407}
    - {t: 5.99, walking_on: true, v_ref: 0.224, yaw_rate_ref: -0.427}
    - {t: 12.68, walking_on: false, v_ref: 0.224, yaw_rate_ref: -0.427}
    - {t: 14.29, walking_on: true, v_ref: 0.224, yaw_rate_ref: -0.427}
    - {t: 18.54, walking_on: true, v_ref: 0.454, yaw_rate_ref: 0.372}
    - {t: 23.41, walking_on: true, v_ref: 0.417, yaw_rate_ref: 0.335}
    - {t: 23.66, walking_on: true, v_ref: 0.38, yaw_rate_ref: 0.298}
    - {t: 23.91, walking_on: true, v_ref: 0.344, yaw_rate_ref: 0.26}
    - {t: 24.16, walking_on: true, v_ref: 0.307, yaw_rate_ref: 0.223}
    - {t: 24.41, walking_on: true, v_ref: 0.27, yaw_rate_ref: 0.186}
    - {t: 24.66, walking_on: true, v_ref: 0.233, yaw_rate_ref: 0.149}
    - {t: 24.91, walking_on: true, v_ref: 0.196, yaw_rate_ref: 0.112}
    - {t: 25.16, walking_on: true, v_ref: 0.16, yaw_rate_ref: 0.074}
    - {t: 25.41, walking_on: true, v_ref: 0.123, yaw_rate_ref: 0.037}
    - {t: 25.66, walking_on: true, v_ref: 0.086, yaw_rate_ref: 0}
