# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-1977.yaml
name: A-1977
description: "Robustness episode A-1977: start workspace, ground compliant"
robot: A-1977.robot.yaml
run: {duration: 30}
world:
  seed: 2031160155
  start:
    height: 0.2
    stance_width: 0.2383
    foot_x: {L1: -0.0625, L2: 0.0345, L3: -0.0355, R1: -0.0391, R2: -0.0042, R3: -0.0305}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.431, yaw_rate_ref: 0}
    - {t: 6.52, walking_on: false, v_ref: 0.431, yaw_rate_ref: 0}
    - {t: 9.39, walking_on: true, v_ref: 0.431, yaw_rate_ref: 0}
    - {t: 13.69, walking_on: false, v_ref: 0.431, yaw_rate_ref: 0}
    - {t: 14.86, walking_on: true, v_ref: 0.431, yaw_rate_ref: 0}
    - {t: 19.62, walking_on: true, v_ref: 0.406, yaw_rate_ref: -0.023}
    - {t: 19.87, walking_on: true, v_ref: 0.38, yaw_rate_ref: -0.047}
    - {t: 20.12, walking_on: true, v_ref: 0.355, yaw_rate_ref: -0.07}
    - {t: 20.37, walking_on: true, v_ref: 0.329, yaw_rate_ref: -0.093}
    - {t: 26.44, walking_on: true, v_ref: 0.393, yaw_rate_ref: 0.497}
