# The pull of Cruse et al. 1998, p. 634: with the positive feedback on, a body pulled
# backwards would go on walking backwards after the pull, which animals never do; the
# supervisor's "walking on" keeps the direction (docs/model.md, "Stance net"). So
# walking_on stays on here, where every stance alpha joint feeds back the movement the
# pull imposes. Pulled twice: walking at v_ref 0.2 m/s (a 9 cm tug at 0.3 m/s, faster
# than it walks), and after v_ref is set to 0 (the reference "stand"; walking_on still
# on), the 5 cm/s tug of the paper's standing animal. The analyser (walknet_analyse
# --scenario) measures each pull; `after` is the 2 s from its end.
name: pull_while_walking
description: Walking at 0.2 m/s, pulled back at 0.3 m/s 4.0-4.3 s; v_ref 0 from 7 s, pulled back at 5 cm/s 10.0-10.5 s.
robot: ../../robots/stick_insect.yaml
run: {duration: 14}
supervisor:
  profile:
    - {t: 0.0, walking_on: true, v_ref: 0.2, yaw_rate_ref: 0.0}
    - {t: 7.0, v_ref: 0.0}
world:
  pull:
    - {from: 4.0, to: 4.3, velocity: [-0.3, 0.0, 0.0]}
    - {from: 10.0, to: 10.5, velocity: [-0.05, 0.0, 0.0]}
expect:
  fell: false
  # Preconditions: each pull carried the body back, so the stance legs were moved
  # backwards (protracted) and fed that movement back.
  pulls.0.displacement_during_m: {max: -0.05}
  pulls.1.displacement_during_m: {max: -0.01}
  # The claim: after neither pull does it walk backwards (backward_after_m is >= 0).
  pulls.0.backward_after_m: {max: 0.01}
  pulls.1.backward_after_m: {max: 0.01}
