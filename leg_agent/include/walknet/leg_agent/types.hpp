#pragma once
// What a leg controller sees and says, as plain structs (no LCM). The converter
// (leg_agent/src/messages.cpp) maps them to and from the walknet LCM types.

#include <array>
#include <optional>
#include <vector>

#include "walknet/kinematics/geometry.hpp"
#include "walknet/legs.hpp"

namespace walknet {

// Values match leg_command_t.state and leg_coordination_t.state.
enum class LegState : int { Stance = 0, Swing = 1, Standing = 2 };

struct LegSensors {
  JointAngles angles = JointAngles::Zero();    // [rad]
  JointAngles velocity = JointAngles::Zero();  // measured over the last step [rad/s]
  bool ground_contact = false;
  double load = 0.0;                 // vertical load on the foot [N]
  std::array<double, 4> obstacle{};  // r1..r4 of the swing net's avoidance reflex [0..1]
};

struct BodyMotion {
  double forward_speed = 0.0;  // [m/s]
  double yaw_rate = 0.0;       // [rad/s], + = left
};

struct SupervisorReference {
  bool walking_on = false;
  double v_ref = 0.0;         // [m/s]
  double yaw_rate_ref = 0.0;  // [rad/s]
};

// CoordinationSignal::hold_distance when no leg within reach holds the body.
inline constexpr int kNoHold = 127;

// What a leg tells its neighbours each tick (leg_coordination_t).
struct CoordinationSignal {
  LegId leg = LegId::L1;
  LegState state = LegState::Standing;
  double seconds_in_state = 0.0;  // since the last lift-off or touch-down [s]
  double step_position = 0.5;     // 0 at the PEP, 1 at the AEP [-]
  double foot_x = 0.0;            // foot along the body axis, relative to the insertion [m]
  double pep_shift = 0.0;         // [m], + = PEP forward = swing earlier
  bool touch_down = false;
  bool lift_off = false;
  bool ground_contact = true;  // its foot is on the ground (rule 4 follows only such a foot)
  int hold_distance = kNoHold;  // 0: this leg holds the body (at its posterior limit, waiting to lift); n: a leg n neighbours away
  JointAngles angles = JointAngles::Zero();
  Eigen::Vector3d foot = Eigen::Vector3d::Zero();  // in the body frame, by this leg's nominal kinematics [m]
};

// The neighbours a leg listens to. An empty slot is a neighbour that does not exist, has
// not spoken yet, or has fallen silent. A silent one (it sent coordination messages
// before: its agent died or its link dropped) may have its foot in the air, frozen there;
// its neighbours lifting too took away a tripod's support. So it counts for rule 1 as a
// swinging leg and keeps this leg on the ground, and exerts no other influence. One that
// never sent a coordination message exerts none at all.
struct Neighbours {
  std::optional<CoordinationSignal> rostral;        // next leg towards the head, same side
  std::optional<CoordinationSignal> caudal;         // next leg towards the tail, same side
  std::optional<CoordinationSignal> contralateral;  // other leg of the same segment
  bool rostral_silent = false;  // heard before, silent now (slot empty)
  bool caudal_silent = false;
  bool contralateral_silent = false;
};

struct LegInputs {
  LegSensors sensors;
  BodyMotion body;
  std::optional<SupervisorReference> supervisor;  // empty: supervisor silent -> stand still
  Neighbours neighbours;
  // The feet of the other legs with ground contact, in the body frame as each leg's own
  // kinematics puts them (CoordinationSignal::foot of the previous tick). Read only until
  // the leg is calibrated (LegController::calibrated()): the node may leave it empty after.
  std::vector<Eigen::Vector3d> other_feet_on_ground;
  double dt = 0.01;  // time since the previous step [s]
};

struct LegOutputs {
  JointAngles velocity = JointAngles::Zero();  // joint-velocity command [rad/s], always finite
  LegState state = LegState::Standing;
  CoordinationSignal coordination;
};

}  // namespace walknet
