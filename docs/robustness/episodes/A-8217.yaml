# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-8217.yaml
name: A-8217
description: "Robustness episode A-8217: start same_step, ground compliant"
robot: A-8217.robot.yaml
run: {duration: 30}
world:
  seed: 330534200
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0703, L2: 0.0303, L3: -0.0497, R1: 0.0703, R2: 0.0303, R3: -0.0497}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
supervisor:
  profile:
    - {t: 0, walking_on: true, v_ref: 0.223, yaw_rate_ref: 0.358}
    - {t: 7.06, walking_on: true, v_ref: 0.497, yaw_rate_ref: 0}
    - {t: 10.07, walking_on: true, v_ref: 0.489, yaw_rate_ref: -0.028}
    - {t: 10.32, walking_on: true, v_ref: 0.482, yaw_rate_ref: -0.057}
    - {t: 10.57, walking_on: true, v_ref: 0.474, yaw_rate_ref: -0.085}
    - {t: 10.82, walking_on: true, v_ref: 0.466, yaw_rate_ref: -0.113}
    - {t: 15.3, walking_on: false, v_ref: 0.466, yaw_rate_ref: -0.113}
    - {t: 17.94, walking_on: true, v_ref: 0.466, yaw_rate_ref: -0.113}
    - {t: 25.05, walking_on: true, v_ref: 0.423, yaw_rate_ref: -0.111}
    - {t: 25.3, walking_on: true, v_ref: 0.38, yaw_rate_ref: -0.108}
    - {t: 25.55, walking_on: true, v_ref: 0.337, yaw_rate_ref: -0.106}
    - {t: 25.8, walking_on: true, v_ref: 0.294, yaw_rate_ref: -0.103}
    - {t: 26.05, walking_on: true, v_ref: 0.251, yaw_rate_ref: -0.101}
    - {t: 26.3, walking_on: true, v_ref: 0.208, yaw_rate_ref: -0.098}
    - {t: 26.55, walking_on: true, v_ref: 0.165, yaw_rate_ref: -0.096}
