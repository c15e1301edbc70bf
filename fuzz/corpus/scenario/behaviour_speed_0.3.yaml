# Speed sweep, v_ref = 0.3 m/s on flat ground (Cruse et al. 1998, p. 634 and Fig. 1;
# docs/model.md "Behaviour targets": tetrapod, back-to-front wave at low speed,
# tripod-like at high speed; the period shortens mainly through a shorter stance).
# scripts/behaviour tabulates step period, stance and swing of the whole sweep.
name: speed_0.3
description: Flat ground, straight walk at v_ref = 0.3 m/s.
robot: ../../robots/stick_insect.yaml
run: {duration: 12, v_ref: 0.3, yaw_rate: 0}
expect:
  fell: false
  mean_speed_mps: {min: 0.225, max: 0.375}   # speed follows v_ref (within 25 %)
  min_legs_in_stance: {min: 3}
