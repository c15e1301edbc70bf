# Compliant substrate under the whole walk (Cruse et al. 1998, p. 635): stance feet sink
# up to 3 cm and wander, so the leg speeds vary unpredictably. Seeded: reproducible
# (tests/sim_kinematic/lockstep_determinism_test.cpp runs it twice for identical logs).
name: compliant
description: Soft ground everywhere; stance feet sink 3 cm and drift.
robot: ../../robots/stick_insect.yaml
run: {duration: 15, v_ref: 0.2, yaw_rate: 0}
world:
  seed: 11
  compliant:
    - {x: [-1.0, 5.0], y: [-2.0, 2.0], sink_rate: 0.03, max_sink: 0.03, drift: 0.03}
expect:
  fell: false
  mean_speed_mps: {min: 0.15, max: 0.25}   # keeps walking, at v_ref (within 25 %)
