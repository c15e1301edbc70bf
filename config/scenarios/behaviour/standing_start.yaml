# Standing and starting (Cruse et al. 1998, p. 634, "walking on"): the robot stands
# (walking_on off) and walking_on at 4 s starts the walk. The pull of the paper (a tug on
# an animal whose positive feedback is on) is pull_while_walking.yaml: with walking_on off
# no joint feeds back its movement, so a pull on this standing robot could not make it
# walk backwards whatever the controller did.
name: standing_start
description: Standing, walking_on at 4.0 s with v_ref 0.2 m/s.
robot: ../../robots/stick_insect.yaml
run: {duration: 12}
supervisor:
  profile:
    - {t: 0.0, walking_on: false, v_ref: 0.2, yaw_rate_ref: 0.0}
    - {t: 4.0, walking_on: true}
expect:
  fell: false
  start.walking_on_s: {min: 3.99, max: 4.01}  # precondition: time_to_walk_s counts from here
  start.time_to_walk_s: {max: 2.0}          # moves 2 cm forward within 2 s of walking_on
  # and walks at v_ref: the window (2-12 s) has 8 s of walking, so 0.8 v_ref within 25 %
  mean_speed_mps: {min: 0.12, max: 0.2}
