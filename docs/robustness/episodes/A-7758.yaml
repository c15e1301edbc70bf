# A robustness episode (walknet_robustness, docs/robustness.md): replay it with
#   ./scripts/walk --scenario A-7758.yaml
name: A-7758
description: "Robustness episode A-7758: start tripod_like, ground compliant"
robot: A-7758.robot.yaml
run: {duration: 30}
world:
  seed: 1020817071
  start:
    height: 0.2
    stance_width: 0.243
    foot_x: {L1: 0.0333, L2: 0.0733, L3: -0.0867, R1: 0.1133, R2: -0.0067, R3: -0.0067}
  compliant:
    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
  block_stance:
    - {leg: R3, from: 6.93, to: 8.85}
supervisor:
  profile:
    - {t: 0, walking_on: false, v_ref: 0.498, yaw_rate_ref: -0.002}
    - {t: 1.02, walking_on: true, v_ref: 0.498, yaw_rate_ref: -0.002}
    - {t: 7.65, walking_on: true, v_ref: 0.284, yaw_rate_ref: 0.457}
    - {t: 13.31, walking_on: true, v_ref: 0.051, yaw_rate_ref: -0.021}
    - {t: 17.8, walking_on: true, v_ref: 0.059, yaw_rate_ref: -0.047}
    - {t: 18.05, walking_on: true, v_ref: 0.067, yaw_rate_ref: -0.073}
    - {t: 18.3, walking_on: true, v_ref: 0.075, yaw_rate_ref: -0.099}
    - {t: 18.55, walking_on: true, v_ref: 0.083, yaw_rate_ref: -0.124}
    - {t: 18.8, walking_on: true, v_ref: 0.091, yaw_rate_ref: -0.15}
    - {t: 19.05, walking_on: true, v_ref: 0.099, yaw_rate_ref: -0.176}
    - {t: 19.3, walking_on: true, v_ref: 0.107, yaw_rate_ref: -0.202}
    - {t: 23.84, walking_on: false, v_ref: 0.107, yaw_rate_ref: -0.202}
    - {t: 26.75, walking_on: true, v_ref: 0.107, yaw_rate_ref: -0.202}
