# Fall and righting (Cruse et al. 1998, p. 635): three tarsi clamped to the ground make
# the walking robot fall; after the clamps release, the legs stand it up and it walks on
# with no special recovery code (the world stands the body up when the loaded feet lift it).
# Which three the paper does not say. With compliant legs (docs/simulator.md) most triples
# no longer fell it — their falls had come from a foot that lost the ground as the body
# tilted. Since a leg held at its posterior limit holds the body (docs/controller.md) 17 of
# the 20 triples do not fell it at all; L3, R2 and R3 held still do (docs/behaviour.md).
name: fall_and_righting
description: L3, R2 and R3 clamped to the ground from 3 s to 6 s while walking at 0.2 m/s.
robot: ../../robots/stick_insect.yaml
run: {duration: 16, v_ref: 0.2, yaw_rate: 0}
world:
  clamp_foot:
    - {leg: L3, from: 3.0, to: 6.0}
    - {leg: R2, from: 3.0, to: 6.0}
    - {leg: R3, from: 3.0, to: 6.0}
expect:
  fell: true                                      # the clamps make it fall
  stand_up.fallen_at_end: false                   # it stood up again
  stand_up.distance_after_stand_up_m: {min: 0.5}  # and walked on
  stand_up.steps_after_stand_up: {min: 12}        # about two steps per leg at least
