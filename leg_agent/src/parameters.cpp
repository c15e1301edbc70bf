#include "walknet/leg_agent/parameters.hpp"

#include "walknet/config_file.hpp"

namespace walknet {
namespace {

std::array<double, 3> perSegment(const ConfigNode& node) {
  node.allowOnly({"front", "middle", "hind"});
  return {node["front"].number(), node["middle"].number(), node["hind"].number()};
}

std::array<double, 3> joints(const ConfigNode& node) { return node.numbers<3>(); }

}  // namespace

ControllerParameters controllerParametersFrom(const ConfigNode& root) {
  root.allowOnly({"step", "selector", "swing", "stance", "coordination", "timing"});
  ControllerParameters p;

  const ConfigNode step = root["step"];
  step.allowOnly({"body_height", "stance_width", "aep_x", "step_length", "posterior_limit", "min_stance_travel",
                  "max_height_calibration", "min_height_to_step", "curve_stance_shortening"});
  p.step.body_height = step["body_height"].positive();
  p.step.stance_width = step["stance_width"].positive();
  p.step.aep_x = perSegment(step["aep_x"]);
  p.step.step_length = step["step_length"].positive();
  p.step.posterior_limit = step["posterior_limit"].numberIn(0, 1);
  p.step.min_stance_travel = step["min_stance_travel"].numberIn(0, p.step.step_length);
  p.step.max_height_calibration = step["max_height_calibration"].numberIn(0, p.step.body_height);
  p.step.min_height_to_step = step["min_height_to_step"].numberIn(0, p.step.body_height);
  p.step.curve_stance_shortening = step["curve_stance_shortening"].numberIn(0, 0.8);

  const ConfigNode selector = root["selector"];
  selector.allowOnly({"swing_starter"});
  p.selector.swing_starter = selector["swing_starter"].numberIn(0, 2);

  const ConfigNode swing = root["swing"];
  swing.allowOnly({"k_alpha", "k_beta", "k_gamma", "lift_beta", "lift_gamma", "beta_target_offset",
                   "lift_velocity", "lift_time", "protraction_ramp", "search_velocity", "max_joint_speed", "avoidance",
                   "avoidance_time"});
  p.swing.k_alpha = swing["k_alpha"].positive();
  p.swing.k_beta = swing["k_beta"].positive();
  p.swing.k_gamma = swing["k_gamma"].positive();
  p.swing.lift_beta = swing["lift_beta"].number();
  p.swing.lift_gamma = swing["lift_gamma"].number();
  p.swing.beta_target_offset = swing["beta_target_offset"].numberIn(-1.5, 1.5);
  p.swing.lift_velocity = swing["lift_velocity"].numberIn(0, 50);
  p.swing.lift_time = swing["lift_time"].positive();
  p.swing.protraction_ramp = swing["protraction_ramp"].numberIn(0, 2);
  p.swing.search_velocity = swing["search_velocity"].numberIn(0, 10);
  p.swing.max_joint_speed = swing["max_joint_speed"].positive();
  p.swing.avoidance_time = swing["avoidance_time"].numberIn(0, 5);
  const ConfigNode avoidance = swing["avoidance"];
  avoidance.allowOnly({"r1", "r2", "r3", "r4"});
  for (int r = 0; r < 4; ++r) p.swing.avoidance[r] = joints(avoidance["r" + std::to_string(r + 1)]);

  const ConfigNode stance = root["stance"];
  stance.allowOnly({"feedback_gain", "gamma_feedback_gain", "walking_on_velocity", "speed_gain", "speed_integral_gain",
                    "speed_reference_floor", "speed_factor_min", "speed_factor_max",
                    "yaw_gain", "height_gain", "max_height_error", "height_lowering_min_load", "ground_search_velocity", "max_joint_speed"});
  p.stance.feedback_gain = stance["feedback_gain"].numberIn(0, 5);
  p.stance.gamma_feedback_gain = stance["gamma_feedback_gain"].numberIn(0, 5);
  p.stance.walking_on_velocity = stance["walking_on_velocity"].numberIn(0, 2);
  p.stance.speed_gain = stance["speed_gain"].numberIn(0, 2);
  p.stance.speed_integral_gain = stance["speed_integral_gain"].numberIn(0, 100);
  p.stance.speed_reference_floor = stance["speed_reference_floor"].numberIn(0.001, 1);
  p.stance.speed_factor_min = stance["speed_factor_min"].numberIn(0, 1);
  p.stance.speed_factor_max = stance["speed_factor_max"].numberIn(1, 5);
  p.stance.yaw_gain = stance["yaw_gain"].number();
  p.stance.height_gain = stance["height_gain"].number();
  p.stance.max_height_error = stance["max_height_error"].numberIn(0.001, 1);
  p.stance.height_lowering_min_load = stance["height_lowering_min_load"].numberIn(0, 1e4);
  p.stance.ground_search_velocity = stance["ground_search_velocity"].numberIn(0, 10);
  p.stance.max_joint_speed = stance["max_joint_speed"].positive();

  const ConfigNode c = root["coordination"];
  c.allowOnly({"reference_step_length", "rule1_ipsilateral", "rule1_contralateral", "rule1_rostral", "rule1_after_touch_down",
               "rule1_hold", "rule2_ipsilateral", "rule2_contralateral", "rule2_start", "rule2_end",
               "rule3_ipsilateral", "rule3_contralateral", "rule3_window_start", "rule3_window_end", "rule3_contralateral_window_start",
               "rule3_contralateral_window_end", "rule4_window_start", "hold_reach"});
  p.coordination.reference_step_length = c["reference_step_length"].positive();
  p.coordination.rule1_ipsilateral = c["rule1_ipsilateral"].number();
  p.coordination.rule1_contralateral = c["rule1_contralateral"].number();
  p.coordination.rule1_rostral = c["rule1_rostral"].number();
  p.coordination.rule1_after_touch_down = c["rule1_after_touch_down"].numberIn(0, 1);
  p.coordination.rule1_hold = c["rule1_hold"].numberIn(0, 5);
  p.coordination.rule2_ipsilateral = c["rule2_ipsilateral"].number();
  p.coordination.rule2_contralateral = c["rule2_contralateral"].number();
  p.coordination.rule2_start = c["rule2_start"].numberIn(0, 5);
  p.coordination.rule2_end = c["rule2_end"].numberIn(p.coordination.rule2_start, 5);
  p.coordination.rule3_ipsilateral = perSegment(c["rule3_ipsilateral"]);
  p.coordination.rule3_contralateral = perSegment(c["rule3_contralateral"]);
  p.coordination.rule3_window_start = c["rule3_window_start"].numberIn(-1, 2);
  p.coordination.rule3_window_end = c["rule3_window_end"].numberIn(-1, p.coordination.rule3_window_start);
  p.coordination.rule3_contralateral_window_start = c["rule3_contralateral_window_start"].numberIn(-1, 2);
  p.coordination.rule3_contralateral_window_end =
      c["rule3_contralateral_window_end"].numberIn(-1, p.coordination.rule3_contralateral_window_start);
  p.coordination.rule4_window_start = c["rule4_window_start"].numberIn(-1, 2);
  p.coordination.hold_reach = c["hold_reach"].integerIn(0, 5);

  const ConfigNode timing = root["timing"];
  timing.allowOnly({"supervisor_timeout", "neighbour_timeout", "input_timeout"});
  p.timing.supervisor_timeout = timing["supervisor_timeout"].positive();
  p.timing.neighbour_timeout = timing["neighbour_timeout"].positive();
  p.timing.input_timeout = timing["input_timeout"].positive();
  return p;
}

ControllerParameters loadControllerParameters(const std::string& file) {
  return controllerParametersFrom(ConfigNode::loadFile(file));
}

ControllerParameters parseControllerParameters(const std::string& yaml_text, const std::string& origin) {
  return controllerParametersFrom(ConfigNode::parse(yaml_text, origin));
}

}  // namespace walknet
