#include "walknet/leg_agent/stance_net.hpp"

#include <algorithm>

namespace walknet {

JointAngles StanceNet::velocity(const LegSensors& sensors, double height, const BodyMotion& body,
                                const SupervisorReference& reference, bool first_tick, double speed_factor,
                                const JointAngles& foot_lowering) const {
  JointAngles w = JointAngles::Zero();
  // beta: the body-height controller, active also when standing; a stance foot that has
  // lost the ground (the body rolled away from it, soft ground gave way) searches for it
  // straight down.
  if (sensors.ground_contact) {
    // Saturated: a body put down level on a slope is 0.2 m too high over its downhill feet,
    // and a leg that corrected that at full gain lifted its foot off the ground at once.
    w[1] = p_.height_gain * std::clamp(height - reference_height_, -p_.max_height_error, p_.max_height_error);
    // A leg lowers the body by lifting its foot against the others. Once it carries little
    // (the others hold the body up: its foot is on the lower side of a step, or on ground
    // that gave way), lifting on only takes its foot off the ground, where its neighbours
    // count on it.
    if (w[1] > 0 && sensors.load < p_.height_lowering_min_load) w[1] = 0.0;
  } else
    w.tail<2>() = p_.ground_search_velocity * foot_lowering.tail<2>();
  if (reference.walking_on) {
    // The swing's last velocity is not a movement the stance should continue. Nor is a
    // foot off the ground moved by the body: what the joints measure then is their own
    // command, and fed back times a speed factor above 1 it would grow every tick up to
    // the joint-speed limit (on hardware a free leg swinging back at full speed).
    const bool passive = sensors.ground_contact && !first_tick;
    const JointAngles measured = passive ? sensors.velocity : JointAngles::Zero();
    w[0] = std::min(p_.feedback_gain * speed_factor * measured[0], -p_.walking_on_velocity);
    w[2] += p_.gamma_feedback_gain * measured[2];
    if (segment(leg_) != kMiddle)  // front and hind legs steer (Cruse et al. 1998, p. 634)
      w[0] += sideSign(leg_) * p_.yaw_gain * (reference.yaw_rate_ref - body.yaw_rate);
  }
  for (int j = 0; j < 3; ++j) w[j] = std::clamp(w[j], -p_.max_joint_speed, p_.max_joint_speed);
  return w;
}

}  // namespace walknet
