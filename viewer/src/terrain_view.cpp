#include "walknet/viewer/terrain_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "walknet/sim_kinematic/terrain.hpp"

namespace walknet::viewer {
namespace {

constexpr double kBottomBelowLowest = 0.05;  // [m] a slab of ground under the lowest surface

}  // namespace

TerrainView terrainView(const WorldConfig& world, const TerrainRegion& region) {
  const double nx_real = std::floor((region.x_hi - region.x_lo) / region.cell);
  const double ny_real = std::floor((region.y_hi - region.y_lo) / region.cell);
  if (!(nx_real >= 1 && ny_real >= 1 && nx_real * ny_real <= 4e6))
    throw std::invalid_argument("terrain region of no cells or too many");
  const int nx = static_cast<int>(nx_real), ny = static_cast<int>(ny_real);
  const Terrain terrain(world.blocks, world.steps, world.tiles, world.ramps);

  TerrainView view;
  view.name = world.name;
  // Heights sampled at cell centres, rounded to a millimetre: a ramp becomes stairs of
  // one cell each, and a flat level one box.
  std::vector<double> h(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
  double lowest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double z = terrain.surfaceHeight(region.x_lo + (i + 0.5) * region.cell, region.y_lo + (j + 0.5) * region.cell);
      const double rounded = std::round(z * 1000.0) / 1000.0;
      h[static_cast<std::size_t>(i) * ny + j] = rounded;
      lowest = std::min(lowest, rounded);
    }
  view.bottom = lowest - kBottomBelowLowest;

  // Runs of one height along y in each row x, then a run grown along x while the next
  // rows hold the same run (a greedy merge: few boxes for steps and blocks).
  std::vector<bool> used(h.size(), false);
  auto at = [&](int i, int j) { return h[static_cast<std::size_t>(i) * ny + j]; };
  auto isUsed = [&](int i, int j) { return used[static_cast<std::size_t>(i) * ny + j]; };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      if (isUsed(i, j)) continue;
      const double top = at(i, j);
      int j_end = j + 1;
      while (j_end < ny && !isUsed(i, j_end) && at(i, j_end) == top) ++j_end;
      int i_end = i + 1;
      auto rowMatches = [&](int row) {
        for (int k = j; k < j_end; ++k)
          if (isUsed(row, k) || at(row, k) != top) return false;
        return true;
      };
      while (i_end < nx && rowMatches(i_end)) ++i_end;
      for (int a = i; a < i_end; ++a)
        for (int b = j; b < j_end; ++b) used[static_cast<std::size_t>(a) * ny + b] = true;
      view.boxes.push_back({region.x_lo + i * region.cell, region.x_lo + i_end * region.cell,
                            region.y_lo + j * region.cell, region.y_lo + j_end * region.cell, top});
    }

  for (const CompliantPatch& p : world.compliant) {
    TerrainBox b{std::max(p.x_lo, region.x_lo), std::min(p.x_hi, region.x_hi), std::max(p.y_lo, region.y_lo),
                 std::min(p.y_hi, region.y_hi), 0.0};
    if (b.x_lo >= b.x_hi || b.y_lo >= b.y_hi) continue;
    b.top = terrain.surfaceHeight(0.5 * (b.x_lo + b.x_hi), 0.5 * (b.y_lo + b.y_hi));
    view.compliant.push_back(b);
  }
  return view;
}

namespace {
nlohmann::json boxJson(const TerrainBox& b) { return {b.x_lo, b.x_hi, b.y_lo, b.y_hi, b.top}; }
}  // namespace

nlohmann::json toJson(const TerrainView& terrain) {
  nlohmann::json boxes = nlohmann::json::array(), compliant = nlohmann::json::array();
  for (const auto& b : terrain.boxes) boxes.push_back(boxJson(b));
  for (const auto& b : terrain.compliant) compliant.push_back(boxJson(b));
  return {{"name", terrain.name}, {"bottom", terrain.bottom}, {"boxes", boxes}, {"compliant", compliant}};
}

nlohmann::json terrainJsonSchema() {
  const nlohmann::json box = {{"description", "[x_lo, x_hi, y_lo, y_hi, top] in metres, world frame"},
                              {"type", "array"},
                              {"items", {{"type", "number"}}},
                              {"minItems", 5},
                              {"maxItems", 5}};
  return {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
          {"title", "walknet.terrain"},
          {"type", "object"},
          {"properties",
           {{"name", {{"type", "string"}}},
            {"bottom", {{"type", "number"}}},
            {"boxes", {{"type", "array"}, {"items", box}}},
            {"compliant", {{"type", "array"}, {"items", box}}}}},
          {"required", {"name", "bottom", "boxes", "compliant"}}};
}

}  // namespace walknet::viewer
