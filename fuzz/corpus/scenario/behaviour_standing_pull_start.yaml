# Standing and starting (Cruse et al. 1998, p. 634, "walking on"): the robot stands
# (walking_on off) and is pulled backwards at 5 cm/s for 0.5 s; it must not walk
# backwards after the pull. Then walking_on comes at 4 s and it starts to walk.
name: standing_pull_start
description: Standing, pulled back 1.0-1.5 s, walking_on at 4.0 s with v_ref 0.2 m/s.
robot: ../../robots/stick_insect.yaml
run: {duration: 12}
supervisor:
  profile:
    - {t: 0.0, walking_on: false, v_ref: 0.2, yaw_rate_ref: 0.0}
    - {t: 4.0, walking_on: true}
world:
  pull:
    - {from: 1.0, to: 1.5, velocity: [-0.05, 0.0, 0.0]}
expect:
  fell: false
  pulls.0.backward_after_m: {max: 0.01}     # no walking backwards after the pull
  start.walking_on_s: {min: 3.99, max: 4.01}
  start.time_to_walk_s: {max: 2.0}          # moves 2 cm forward within 2 s of walking_on
  mean_speed_mps: {min: 0.08}               # and walks (window 2-12 s, 8 s of walking)
