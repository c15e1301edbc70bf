#pragma once
// Every tunable number of the leg controller. They are read from one file,
// config/controller.yaml, which documents each of them; there are no defaults in code.

#include <array>
#include <string>

namespace walknet {

class ConfigNode;

struct StepParameters {
  double body_height = 0;       // reference height of the insertions above the ground [m]
  double stance_width = 0;      // lateral foot distance from the insertion at touch-down [m]
  std::array<double, 3> aep_x{};  // anterior extreme position per segment, relative to the insertion [m]
  double step_length = 0;       // |AEP - PEP| without coordination [m]
  double posterior_limit = 0;   // a stance foot stops retracting this far behind the PEP [m]
  double min_stance_travel = 0; // the shifted PEP stays at least this far behind the AEP [m]
  double max_height_calibration = 0;  // largest height-reading offset a leg accepts at its first ground contact [m]
  double min_height_to_step = 0;  // a stance leg whose height reading is below this does not lift off: stand up first [m]
  double curve_stance_shortening = 0;  // in a curve an inner leg's stance is shortened by this share of what gives it the outer legs' step period [-]
};

struct SelectorParameters {
  double swing_starter = 0;  // after a lift-off, ground contact is ignored this long [s]
};

struct SwingParameters {
  double k_alpha = 0;         // alpha velocity per rad of alpha error [1/s]
  double k_beta = 0;          // beta velocity per rad of beta error [1/s]
  double k_gamma = 0;         // gamma velocity per rad of gamma error [1/s]
  double lift_beta = 0;       // beta velocity per rad of remaining alpha travel [1/s]
  double lift_gamma = 0;      // gamma velocity per rad of remaining alpha travel [1/s]
  double beta_target_offset = 0;  // aim this far below the target, so the foot seeks the ground [rad]
  // The velocity profile (the "NL" of Cruse et al. 1998, Fig. 4): the leg first lifts, then
  // protracts, so that it does not drag its foot forward on the ground.
  double lift_velocity = 0;   // extra beta velocity at the start of the swing, decaying [rad/s]
  double lift_time = 0;       // time constant of that decay [s]
  double protraction_ramp = 0;  // alpha velocity grows from 0 to full over this time [s]
  double search_velocity = 0;   // once alpha has arrived, beta lowers the foot at least this fast [rad/s]
  double max_joint_speed = 0;     // [rad/s]
  // Avoidance reflex (Cruse et al. 1998, Fig. 4, r1..r4): joint velocities added per unit
  // of each obstacle input [rad/s], rows r1..r4, columns alpha, beta, gamma.
  std::array<std::array<double, 3>, 4> avoidance{};
  // An obstacle input outlasts its contact, decaying with this time constant, so that the
  // avoidance is a "brief" movement and not a chatter of one tick on, one
  // tick off as the foot leaves the face and the swing net brings it back [s].
  double avoidance_time = 0;
};

struct StanceParameters {
  double feedback_gain = 0;      // g of the positive velocity feedback on alpha [-]
  double gamma_feedback_gain = 0;  // g of the positive velocity feedback on gamma [-]
  double walking_on_velocity = 0;  // retraction velocity of alpha that "walking on" guarantees [rad/s]
  double speed_gain = 0;         // speed factor per unit of relative speed error (speed_control.hpp) [-]
  double speed_integral_gain = 0;  // ... and its integral's growth per unit error [1/s]
  double speed_reference_floor = 0;  // the relative error's denominator is at least this [m/s]
  double speed_factor_min = 0;   // saturation of the speed factor [-]
  double speed_factor_max = 0;
  double yaw_gain = 0;           // alpha velocity of front and hind legs per rad/s of yaw error [-]
  double height_gain = 0;        // beta velocity per m of height error [rad/(s m)]
  double max_height_error = 1;   // the height error the controller acts on saturates here [m]
  double height_lowering_min_load = 0;  // a stance leg lowers the body only while its foot carries this [N]
  double ground_search_velocity = 0;  // beta lowers the foot this fast while a stance leg has lost the ground [rad/s]
  double max_joint_speed = 0;    // [rad/s]
};

// Coordination rules 1-3 (Cruse et al. 1998, Fig. 2). Weights are PEP shifts in metres for
// a 0.16 m step and are scaled with StepParameters::step_length.
struct CoordinationParameters {
  double rule1_ipsilateral = 0, rule1_contralateral = 0;  // while the sender swings (< 0)
  double rule1_rostral = 0;  // the same from the rostral leg: no two neighbours swing at once (< 0)
  double rule1_after_touch_down = 0;   // activity for `rule1_hold` after the sender's touch-down [-]
  double rule1_hold = 0;               // [s]
  double rule2_ipsilateral = 0, rule2_contralateral = 0;  // shortly after the sender's touch-down (> 0)
  double rule2_start = 0, rule2_end = 0;  // window after the sender's touch-down [s]
  std::array<double, 3> rule3_ipsilateral{};    // per receiving segment (front unused) [m]
  std::array<double, 3> rule3_contralateral{};  // per segment [m]
  double rule3_window_start = 0, rule3_window_end = 0;  // sender's step position window (1 = AEP) [-]
  // ... from the contralateral leg: earlier in the sender's stance, so that the two legs of
  // a segment alternate (docs/controller.md, "Fourth tuning") [-]
  double rule3_contralateral_window_start = 0, rule3_contralateral_window_end = 0;
  double rule4_window_start = 0;  // rule 4 follows the rostral foot only at or before this step position (1 = AEP) [-]
  double reference_step_length = 0;  // the step the weights were given for [m]
  int hold_reach = 0;  // a leg held at its posterior limit stops the stance of legs up to this many neighbours away (0: off) [-]
};

struct TimingParameters {
  double supervisor_timeout = 0;  // silent supervisor -> stand still [s]
  double neighbour_timeout = 0;   // silent neighbour -> no influence, not waited for [s]
  double input_timeout = 0;       // longest wait for a tick's inputs before using what is there [s]
};

struct ControllerParameters {
  StepParameters step;
  SelectorParameters selector;
  SwingParameters swing;
  StanceParameters stance;
  CoordinationParameters coordination;
  TimingParameters timing;
};

ControllerParameters controllerParametersFrom(const ConfigNode& root);
// Throws ConfigError naming the file and the field.
ControllerParameters loadControllerParameters(const std::string& file);
// The same from YAML text; `origin` stands for the file name in errors.
ControllerParameters parseControllerParameters(const std::string& yaml_text, const std::string& origin);

}  // namespace walknet
