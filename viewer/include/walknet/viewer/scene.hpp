#pragma once
// The view as foxglove.SceneUpdate messages (JSON encoding), for the 3-D panel of Foxglove
// or Lichtblick, and for MCAP files: the body as a box, each leg as a line through its
// joints in the stance or swing colour, the feet as spheres, the support polygon as a
// loop; the terrain as boxes. Everything in frame "world". Pure.

#include <cstdint>

#include <nlohmann/json.hpp>

#include "walknet/kinematics/geometry.hpp"
#include "walknet/viewer/robot_view.hpp"
#include "walknet/viewer/terrain_view.hpp"

namespace walknet::viewer {

struct Rgba {
  double r, g, b, a;
};
// The colours of a leg by its controller state; viewer/web/view.js uses the same.
inline constexpr Rgba kStanceColour{0.12, 0.47, 0.71, 1.0};
inline constexpr Rgba kSwingColour{1.0, 0.50, 0.05, 1.0};
inline constexpr Rgba kOtherColour{0.55, 0.55, 0.55, 1.0};

nlohmann::json sceneUpdate(const ViewFrame& frame, const RobotGeometry& geometry, std::uint64_t time_ns);
nlohmann::json sceneUpdate(const TerrainView& terrain);
// The JSON Schema of the parts of foxglove.SceneUpdate these messages use.
nlohmann::json sceneUpdateJsonSchema();

}  // namespace walknet::viewer
