#include "walknet/viewer/scene.hpp"

#include <Eigen/Geometry>

#include "walknet/kinematics/body_fit.hpp"

namespace walknet::viewer {
namespace {

using nlohmann::json;

json xyz(const Eigen::Vector3d& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }
json colour(const Rgba& c) { return {{"r", c.r}, {"g", c.g}, {"b", c.b}, {"a", c.a}}; }
json pose(const Eigen::Vector3d& position, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  return {{"position", xyz(position)}, {"orientation", {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}}}};
}
json stamp(std::uint64_t ns) { return {{"sec", ns / 1'000'000'000u}, {"nsec", ns % 1'000'000'000u}}; }

// A SceneEntity with every list the schema has, so that a reader that needs them all finds them.
json entity(const std::string& id, std::uint64_t time_ns) {
  return {{"timestamp", stamp(time_ns)}, {"frame_id", "world"}, {"id", id}, {"lifetime", stamp(0)},
          {"frame_locked", false}, {"metadata", json::array()}, {"arrows", json::array()},
          {"cubes", json::array()}, {"spheres", json::array()}, {"cylinders", json::array()},
          {"lines", json::array()}, {"triangles", json::array()}, {"texts", json::array()},
          {"models", json::array()}};
}

// Foxglove's LinePrimitive types.
constexpr int kLineStrip = 0, kLineLoop = 1;

json line(int type, const std::vector<Eigen::Vector3d>& points, double thickness, const Rgba& c) {
  json pts = json::array();
  for (const auto& p : points) pts.push_back(xyz(p));
  return {{"type", type}, {"pose", pose(Eigen::Vector3d::Zero())}, {"thickness", thickness},
          {"scale_invariant", false}, {"points", pts}, {"color", colour(c)}, {"colors", json::array()},
          {"indices", json::array()}};
}

const Rgba& legColour(const LegFrame& leg) {
  if (leg.state == analysis::ControllerState::Swing) return kSwingColour;
  if (leg.state == analysis::ControllerState::Stance) return kStanceColour;
  return kOtherColour;
}

}  // namespace

json sceneUpdate(const ViewFrame& f, const RobotGeometry& geometry, std::uint64_t time_ns) {
  json robot = entity(f.prefix + "robot", time_ns);
  const Pose body = Pose::fromRollPitchYaw(f.body.roll_pitch_yaw, f.body.position);
  robot["cubes"].push_back({{"pose", pose(f.body.position, Eigen::Quaterniond(body.rotation))},
                            {"size", xyz({geometry.body.length, geometry.body.width, 0.04})},
                            {"color", colour({0.3, 0.3, 0.3, 1.0})}});
  for (const LegFrame& leg : f.legs) {
    if (!leg.sensor_tick) continue;
    robot["lines"].push_back(line(kLineStrip, {leg.points.begin(), leg.points.end()}, 0.02, legColour(leg)));
    robot["spheres"].push_back({{"pose", pose(leg.points[3])},
                                {"size", xyz({0.03, 0.03, 0.03})},
                                {"color", colour(legColour(leg))}});
  }
  if (f.support.size() >= 3) robot["lines"].push_back(line(kLineLoop, f.support, 0.008, {0.1, 0.6, 0.1, 1.0}));
  return {{"deletions", json::array()}, {"entities", {robot}}};
}

json sceneUpdate(const TerrainView& terrain) {
  json ground = entity("terrain", 0);
  for (const TerrainBox& b : terrain.boxes) {
    const Eigen::Vector3d centre(0.5 * (b.x_lo + b.x_hi), 0.5 * (b.y_lo + b.y_hi), 0.5 * (b.top + terrain.bottom));
    ground["cubes"].push_back({{"pose", pose(centre)},
                               {"size", xyz({b.x_hi - b.x_lo, b.y_hi - b.y_lo, b.top - terrain.bottom})},
                               {"color", colour({0.72, 0.70, 0.64, 1.0})}});
  }
  for (const TerrainBox& b : terrain.compliant) {
    const Eigen::Vector3d centre(0.5 * (b.x_lo + b.x_hi), 0.5 * (b.y_lo + b.y_hi), b.top + 0.001);
    ground["cubes"].push_back({{"pose", pose(centre)},
                               {"size", xyz({b.x_hi - b.x_lo, b.y_hi - b.y_lo, 0.002})},
                               {"color", colour({0.45, 0.30, 0.15, 0.6})}});
  }
  return {{"deletions", json::array()}, {"entities", {ground}}};
}

json sceneUpdateJsonSchema() {
  const json number = {{"type", "number"}};
  const json vector3 = {{"type", "object"},
                        {"properties", {{"x", number}, {"y", number}, {"z", number}}},
                        {"required", {"x", "y", "z"}}};
  const json quaternion = {{"type", "object"},
                           {"properties", {{"x", number}, {"y", number}, {"z", number}, {"w", number}}},
                           {"required", {"x", "y", "z", "w"}}};
  const json color = {{"type", "object"},
                      {"properties", {{"r", number}, {"g", number}, {"b", number}, {"a", number}}},
                      {"required", {"r", "g", "b", "a"}}};
  const json pose_schema = {{"type", "object"},
                            {"properties", {{"position", vector3}, {"orientation", quaternion}}},
                            {"required", {"position", "orientation"}}};
  const json time = {{"type", "object"},
                     {"properties", {{"sec", {{"type", "integer"}}}, {"nsec", {{"type", "integer"}}}}},
                     {"required", {"sec", "nsec"}}};
  const json shape = {{"type", "object"},
                      {"properties", {{"pose", pose_schema}, {"size", vector3}, {"color", color}}},
                      {"required", {"pose", "size", "color"}}};
  const json line_schema = {{"type", "object"},
                            {"properties",
                             {{"type", {{"type", "integer"}, {"enum", {0, 1, 2}}}},
                              {"pose", pose_schema},
                              {"thickness", number},
                              {"scale_invariant", {{"type", "boolean"}}},
                              {"points", {{"type", "array"}, {"items", vector3}}},
                              {"color", color},
                              {"colors", {{"type", "array"}, {"items", color}}},
                              {"indices", {{"type", "array"}, {"items", {{"type", "integer"}}}}}}},
                            {"required", {"type", "pose", "thickness", "scale_invariant", "points", "color"}}};
  const json any_list = {{"type", "array"}};
  const json entity_schema = {
      {"type", "object"},
      {"properties",
       {{"timestamp", time}, {"frame_id", {{"type", "string"}}}, {"id", {{"type", "string"}}},
        {"lifetime", time}, {"frame_locked", {{"type", "boolean"}}}, {"metadata", any_list},
        {"arrows", any_list}, {"cubes", {{"type", "array"}, {"items", shape}}},
        {"spheres", {{"type", "array"}, {"items", shape}}}, {"cylinders", any_list},
        {"lines", {{"type", "array"}, {"items", line_schema}}}, {"triangles", any_list}, {"texts", any_list},
        {"models", any_list}}},
      {"required", {"timestamp", "frame_id", "id", "lifetime", "frame_locked", "cubes", "spheres", "lines"}}};
  return {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
          {"title", "foxglove.SceneUpdate"},
          {"type", "object"},
          {"properties",
           {{"deletions", any_list}, {"entities", {{"type", "array"}, {"items", entity_schema}}}}},
          {"required", {"deletions", "entities"}}};
}

}  // namespace walknet::viewer
