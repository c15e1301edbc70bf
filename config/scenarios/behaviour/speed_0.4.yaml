# Speed sweep, v_ref = 0.4 m/s on flat ground (Cruse et al. 1998, p. 634 and Fig. 1;
# docs/model.md "Behaviour targets": tetrapod, back-to-front wave at low speed,
# tripod-like at high speed; the period shortens mainly through a shorter stance).
# scripts/behaviour tabulates step period, stance and swing of the whole sweep.
name: speed_0.4
description: Flat ground, straight walk at v_ref = 0.4 m/s.
robot: ../../robots/stick_insect.yaml
run: {duration: 12, v_ref: 0.4, yaw_rate: 0}
expect:
  fell: false
  mean_speed_mps: {min: 0.3, max: 0.5}   # speed follows v_ref (within 25 %)
  gait: tripod                             # L1 R2 L3 / R1 L2 R3, phases about 0.5
  leg_means.duty_factor: {min: 0.4, max: 0.6}   # tripod: about 0.5
