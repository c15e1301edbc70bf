#include "walknet/viewer/robot_view.hpp"

#include <algorithm>
#include <cmath>

#include "walknet/kinematics/body_fit.hpp"

namespace walknet::viewer {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

const char* stateName(const std::optional<analysis::ControllerState>& s) {
  if (!s) return "unknown";
  switch (*s) {
    case analysis::ControllerState::Stance: return "stance";
    case analysis::ControllerState::Swing: return "swing";
    case analysis::ControllerState::Standing: return "standing";
  }
  return "unknown";
}

// A finite number, or null: JSON has no infinity (the margin with fewer than three feet).
nlohmann::json finiteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

RobotView::RobotView(std::string prefix, const RobotGeometry& geometry) : prefix_(std::move(prefix)) {
  for (LegId leg : kAllLegs) kinematics_.emplace_back(geometry.leg(leg));
}

void RobotView::onBody(const analysis::BodySample& body) {
  body_ = body;
  changed_ = true;
}

void RobotView::onSensor(LegId leg, const analysis::LegSensorSample& sensor) {
  legs_[index(leg)].sensor = sensor;
  changed_ = true;
}

void RobotView::onCommand(LegId leg, const analysis::LegCommandSample& command) {
  Leg& l = legs_[index(leg)];
  l.command = command;
  // A swing shorter than the interval between two frames still shows in the gait diagram.
  l.swung = l.swung || command.state == analysis::ControllerState::Swing;
  changed_ = true;
}

void RobotView::onSupervisor(const analysis::SupervisorSample& reference) {
  reference_ = reference;
  changed_ = true;
}

ViewFrame RobotView::frame() {
  ViewFrame f;
  f.prefix = prefix_;
  f.body = *body_;
  f.reference = reference_;
  const Pose pose = Pose::fromRollPitchYaw(f.body.roll_pitch_yaw, f.body.position);
  std::vector<Eigen::Vector2d> feet_xy;
  std::vector<Eigen::Vector3d> feet;
  for (LegId leg : kAllLegs) {
    Leg& l = legs_[index(leg)];
    LegFrame& out = f.legs[index(leg)];
    if (l.command) {
      out.state = l.command->state;
      out.command_tick = l.command->tick;
    }
    out.swung = l.swung || out.state == analysis::ControllerState::Swing;
    l.swung = false;
    if (!l.sensor) continue;
    out.sensor_tick = l.sensor->tick;
    out.contact = l.sensor->ground_contact;
    const auto chain = kinematics_[index(leg)].jointPositions(l.sensor->angles);
    for (std::size_t i = 0; i < chain.size(); ++i) out.points[i] = pose.toWorld(chain[i]);
    if (out.contact) {
      feet.push_back(out.points[3]);
      feet_xy.push_back(out.points[3].head<2>());
    }
  }
  // The hull is of the feet's x, y (kinematics' convexHull, the one the margin uses); each
  // corner is a foot's own copied coordinates, so it finds its foot by equality.
  if (feet.size() >= 3)
    for (const Eigen::Vector2d& corner : convexHull(feet_xy))
      for (std::size_t i = 0; i < feet.size(); ++i)
        if (feet_xy[i] == corner) {
          f.support.push_back(feet[i]);
          break;
        }
  changed_ = false;
  return f;
}

nlohmann::json toJson(const ViewFrame& f, const RobotGeometry& geometry) {
  nlohmann::json legs = nlohmann::json::array();
  for (LegId leg : kAllLegs) {
    const LegFrame& l = f.legs[index(leg)];
    nlohmann::json points = nlohmann::json::array();
    if (l.sensor_tick)
      for (const auto& p : l.points) points.push_back(vec(p));
    legs.push_back({{"leg", std::string(name(leg))},
                    {"sensor_tick", l.sensor_tick ? nlohmann::json(*l.sensor_tick) : nlohmann::json(nullptr)},
                    {"state", stateName(l.state)},
                    {"command_tick", l.command_tick ? nlohmann::json(*l.command_tick) : nlohmann::json(nullptr)},
                    {"swung", l.swung},
                    {"contact", l.contact},
                    {"points", points}});
  }
  nlohmann::json support = nlohmann::json::array();
  for (const auto& p : f.support) support.push_back(vec(p));
  nlohmann::json reference = nullptr;
  if (f.reference)
    reference = {{"walking_on", f.reference->walking_on},
                 {"v_ref", f.reference->v_ref},
                 {"yaw_rate_ref", f.reference->yaw_rate_ref}};
  return {{"prefix", f.prefix},
          {"tick", f.body.tick},
          {"time", 1e-6 * static_cast<double>(f.body.utime)},
          {"body",
           {{"position", vec(f.body.position)},
            {"roll_pitch_yaw", vec(f.body.roll_pitch_yaw)},
            {"length", geometry.body.length},
            {"width", geometry.body.width},
            {"forward_speed", f.body.forward_speed},
            {"yaw_rate", f.body.yaw_rate},
            {"stability_margin", finiteOrNull(f.body.stability_margin)},
            {"supported", f.body.supported},
            {"fallen", f.body.fallen}}},
          {"legs", legs},
          {"support", support},
          {"reference", reference}};
}

nlohmann::json frameJsonSchema() {
  const nlohmann::json number = {{"type", "number"}};
  const nlohmann::json point = {{"type", "array"}, {"items", number}, {"minItems", 3}, {"maxItems", 3}};
  const nlohmann::json leg = {
      {"type", "object"},
      {"properties",
       {{"leg", {{"enum", {"L1", "L2", "L3", "R1", "R2", "R3"}}}},
        {"sensor_tick", {{"type", {"integer", "null"}}}},
        {"state", {{"enum", {"stance", "swing", "standing", "unknown"}}}},
        {"command_tick", {{"type", {"integer", "null"}}}},
        {"swung", {{"type", "boolean"}}},
        {"contact", {{"type", "boolean"}}},
        {"points", {{"type", "array"}, {"items", point}, {"maxItems", 4}}}}},
      {"required", {"leg", "sensor_tick", "state", "command_tick", "swung", "contact", "points"}}};
  const nlohmann::json body = {
      {"type", "object"},
      {"properties",
       {{"position", point},
        {"roll_pitch_yaw", point},
        {"length", number},
        {"width", number},
        {"forward_speed", number},
        {"yaw_rate", number},
        {"stability_margin", {{"type", {"number", "null"}}}},
        {"supported", {{"type", "boolean"}}},
        {"fallen", {{"type", "boolean"}}}}},
      {"required", {"position", "roll_pitch_yaw", "length", "width", "forward_speed", "yaw_rate",
                    "stability_margin", "supported", "fallen"}}};
  const nlohmann::json reference = {
      {"type", {"object", "null"}},
      {"properties", {{"walking_on", {{"type", "boolean"}}}, {"v_ref", number}, {"yaw_rate_ref", number}}}};
  return {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
          {"title", "walknet.view_frame"},
          {"type", "object"},
          {"properties",
           {{"prefix", {{"type", "string"}}},
            {"tick", {{"type", "integer"}}},
            {"time", number},
            {"body", body},
            {"legs", {{"type", "array"}, {"items", leg}, {"minItems", 6}, {"maxItems", 6}}},
            {"support", {{"type", "array"}, {"items", point}}},
            {"reference", reference}}},
          {"required", {"prefix", "tick", "time", "body", "legs", "support", "reference"}}};
}

}  // namespace walknet::viewer
