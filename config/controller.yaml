# Leg-controller parameters, shared by all six leg agents (leg_agent --config). Every
# field is required; units in brackets. Values from later Walknet work
# (the reaCog code of Schilling et al. 2013, scaled to this robot; docs/model.md) unless marked
# "tuned", which means chosen here so that the behaviour targets hold (docs/controller.md).

step:
  body_height: 0.20          # reference height of the leg insertions above ground [m]
  stance_width: 0.243        # foot distance from the insertion, sideways, at the AEP [m]
  aep_x: {front: 0.12, middle: 0.08, hind: 0.00}   # AEP along the body, from the insertion [m]
  step_length: 0.16          # PEP = AEP - step_length [m]
  posterior_limit: 0.03      # a stance foot stops retracting this far behind its PEP (rule 1 holds it there) [m] tuned (robustness benchmark, docs/controller.md)
  min_stance_travel: 0.085   # rules 2/3 never move the PEP closer than this to the AEP [m] tuned (robustness benchmark, docs/controller.md "Sixth tuning")
  max_height_calibration: 0.2  # at its first ground contact a leg's zero is how far its foot reads below the ground plane of the feet, up to this offset; 0 = off [m] (added here: injured leg, docs/controller.md)
  min_height_to_step: 0.12   # a stance leg reading less height than this does not lift off: a body that just stood up after a fall is raised first [m] (added here, docs/controller.md)
  curve_stance_shortening: 0.5  # in a curve an inner leg's stance (and its posterior limit) is shortened by this share of what gives it the outer legs' step period [-] (added here) tuned (robustness benchmark, docs/controller.md "Eighth tuning")

selector:
  swing_starter: 0.2         # ground contact is ignored this long after lift-off [s]

swing:
  k_alpha: 12.5              # [1/s] tuned (robustness benchmark)
  k_beta: 6.0                # [1/s] tuned
  k_gamma: 6.0               # [1/s] tuned
  lift_beta: 4.0             # beta up per rad of alpha still to go [1/s] tuned
  lift_gamma: -2.0           # tibia flexes while far from the target [1/s] tuned
  beta_target_offset: -0.15  # aim below the target so the foot searches for the ground [rad] tuned
  lift_velocity: 3.0         # extra beta velocity at lift-off, decaying [rad/s] tuned
  lift_time: 0.08            # ... with this time constant [s] tuned
  protraction_ramp: 0.08     # alpha speeds up from 0 over this time after lift-off [s] tuned
  search_velocity: 1.0       # once alpha has arrived (within 0.05 rad) without ground contact, beta lowers the foot at least this fast [rad/s] (added here: uneven ground, docs/controller.md) tuned (robustness benchmark)
  max_joint_speed: 6.2       # [rad/s]
  avoidance:                 # added per unit obstacle input: [alpha, beta, gamma] [rad/s]
    r1: [0.0, 4.0, 10.0]     # foot blocked in front: lift the femur, extend the tibia tuned
    r2: [0.0, 4.0, 10.0]     # tibia touches: the same tuned
    r3: [-2.0, 5.0, 0.0]     # knee touches: lift the femur
    r4: [0.0, 3.0, -1.0]     # foot blocked sideways: lift
  avoidance_time: 0.15       # an obstacle input decays this slowly after the contact ends [s] (added here: obstacle) tuned
stance:
  feedback_gain: 1.0         # positive velocity feedback on alpha [-]
  gamma_feedback_gain: 0.0   # on gamma [-]; the paper uses 1, see docs/controller.md ("open") tuned
  walking_on_velocity: 0.05  # alpha always retracts at least this fast when walking [rad/s]
  speed_gain: 1.0            # speed factor = clamp(1 + speed_gain * e + integral), e: relative speed error of the ground under the foot (leg_agent/include/walknet/leg_agent/speed_control.hpp) [-] tuned (robustness benchmark)
  speed_integral_gain: 5.0   # the integral grows by this per unit error and second [1/s] tuned (robustness benchmark)
  speed_reference_floor: 0.05  # e = (v_ref_foot - v_foot) / max(v_ref_foot, this) [m/s]
  speed_factor_min: 0.7      # [-] tuned (robustness benchmark, docs/controller.md "Ninth tuning")
  speed_factor_max: 2.2      # [-] tuned (robustness benchmark)
  yaw_gain: 0.0              # front/hind alpha velocity per rad/s yaw error [-] tuned (robustness benchmark)
  height_gain: 5.0           # beta velocity per m of height error [rad/(s m)] tuned
  max_height_error: 0.08    # the height error the beta controller acts on is clamped to this: a stance foot corrects the body's height slowly enough not to be taken off the ground by it [m] (added here: starts on a slope, docs/controller.md) tuned (robustness benchmark)
  height_lowering_min_load: 20.0  # a stance leg lowers the body (lifts its foot against the others) only while its foot carries this: the even share of the 12 kg robot's weight on six feet [N] (added here: uneven ground, docs/controller.md) tuned (robustness benchmark)
  ground_search_velocity: 0.5  # a stance foot without ground contact is lowered this fast [rad/s] tuned
  max_joint_speed: 6.2       # [rad/s]

coordination:
  reference_step_length: 0.16   # the weights below are for this step; scaled to step.length
  rule1_ipsilateral: -0.2       # caudal -> rostral, while the sender swings [m]
  rule1_contralateral: -0.15    # between the two legs of a segment [m] tuned (robustness benchmark, docs/controller.md "Fifth tuning")
  rule1_rostral: -0.2           # rostral -> caudal: no two neighbours swing at once [m] (added here)
  rule1_after_touch_down: 0.25  # sender activity just after its touch-down [-]
  rule1_hold: 0.02              # ... for this long [s] tuned (robustness benchmark, docs/controller.md "Seventh tuning")
  rule2_ipsilateral: 0.09       # caudal -> rostral, shortly after the sender's touch-down [m] (reaCog 0.08) tuned
  rule2_contralateral: 0.03     # [m] tuned (robustness benchmark, docs/controller.md "Seventh tuning")
  rule2_start: 0.02             # window after the sender's touch-down [s]
  rule2_end: 0.12               # [s]
  rule3_ipsilateral: {front: 0.0, middle: 0.045, hind: 0.06}      # rostral -> caudal [m]
  rule3_contralateral: {front: 0.1, middle: 0.05, hind: 0.066}    # [m] (reaCog: 0.1, 0, 0.033) tuned (robustness benchmark)
  rule3_window_start: 0.5       # sender's step position (1 = AEP, 0 = PEP) where rule 3 starts [-]
  rule3_window_end: 0.1         # ... and ends [-]
  rule3_contralateral_window_start: 0.7  # the same from the contralateral leg [-] (added here: the legs of a segment alternate, docs/controller.md) tuned (robustness benchmark)
  rule3_contralateral_window_end: 0.4    # [-] tuned (robustness benchmark)
  rule4_window_start: 0.5       # rule 4 (target net) follows the rostral foot only while it stands in the front half of its step; else the AEP [-] (added here, docs/controller.md) tuned (robustness benchmark)
  hold_reach: 3                 # a stance leg at its posterior limit that may not lift yet stops the stance movement of the legs up to this many neighbours away (3: all); 0 = off [-] (added here, docs/controller.md)

timing:
  supervisor_timeout: 1.0    # no supervisor command for this long: stand still [s]
  neighbour_timeout: 0.5     # no coordination message for this long: neighbour is silent [s]
  input_timeout: 0.25        # longest wait for a tick's inputs before acting on what is there [s]
