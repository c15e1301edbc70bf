#pragma once
// What the view shows of one robot (one channel prefix), from the samples its messages
// carry: the body pose, every leg's chain in the world from its joint angles by the
// project's forward kinematics (LegKinematics::jointPositions, the controller's), stance
// and swing, the feet on the ground and their support polygon, the references against
// the measured motion. Pure: no bus, no clock, no sockets.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "walknet/analysis/run_record.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/kinematics/leg_kinematics.hpp"
#include "walknet/legs.hpp"

namespace walknet::viewer {

struct LegFrame {
  std::optional<std::int64_t> sensor_tick;  // the tick of the angles drawn; none before the first
  std::optional<analysis::ControllerState> state;  // the agent's last command; none before it
  std::optional<std::int64_t> command_tick;         // the tick that command answered
  bool swung = false;             // in swing at some command since the previous frame
  bool contact = false;           // the foot's contact sensor
  std::array<Eigen::Vector3d, 4> points{};  // alpha, beta, gamma joint and foot, world frame [m]
};

struct ViewFrame {
  std::string prefix;
  analysis::BodySample body;
  std::array<LegFrame, kLegCount> legs{};
  // The feet in contact, ordered around their convex hull (counter-clockwise from above),
  // world frame; empty with fewer than three.
  std::vector<Eigen::Vector3d> support;
  std::optional<analysis::SupervisorSample> reference;  // the supervisor's last command
};

class RobotView {
 public:
  RobotView(std::string prefix, const RobotGeometry& geometry);

  const std::string& prefix() const { return prefix_; }
  void onBody(const analysis::BodySample& body);
  void onSensor(LegId leg, const analysis::LegSensorSample& sensor);
  void onCommand(LegId leg, const analysis::LegCommandSample& command);
  void onSupervisor(const analysis::SupervisorSample& reference);

  // True once a body state arrived and something changed since the last frame().
  bool hasNewFrame() const { return body_.has_value() && changed_; }
  // The robot now (call only once a body state arrived); starts the next "swung" interval.
  ViewFrame frame();

 private:
  struct Leg {
    std::optional<analysis::LegSensorSample> sensor;
    std::optional<analysis::LegCommandSample> command;
    bool swung = false;
  };
  std::string prefix_;
  std::vector<LegKinematics> kinematics_;
  std::optional<analysis::BodySample> body_;
  std::array<Leg, kLegCount> legs_{};
  std::optional<analysis::SupervisorSample> reference_;
  bool changed_ = false;
};

// The frame as the page reads it (viewer/web/view.js); its schema is frameJsonSchema().
nlohmann::json toJson(const ViewFrame& frame, const RobotGeometry& geometry);
nlohmann::json frameJsonSchema();

}  // namespace walknet::viewer
