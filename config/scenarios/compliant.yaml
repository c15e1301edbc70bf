# Soft ground from x = -1 to 3 m: stance feet sink up to 2 cm and wander, so leg speeds
# vary unpredictably (docs/model.md, "Compliant ground"). Seeded: reproducible.
name: compliant
description: Compliant substrate under the whole walk; feet sink 2 cm and drift.
robot: ../robots/stick_insect.yaml
world:
  seed: 7
  compliant:
    - {x: [-1.0, 3.0], y: [-1.0, 1.0], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}
