#pragma once
// The ground of a scenario as boxes to draw: the simulator's own surface
// (sim_kinematic's Terrain, from the scenario's blocks, steps, tiles and ramps) sampled on
// a grid and merged into as few boxes as have one height each, so the view draws the
// world the robot walks on, not a second reading of the scenario file. Compliant patches
// lie on top as flat areas. Pure.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "walknet/scenario/scenario.hpp"

namespace walknet::viewer {

// Where and how finely the surface is sampled [m]. A scenario's features lie within a few
// metres of the start, along +x.
struct TerrainRegion {
  double x_lo = -2.0, x_hi = 8.0;
  double y_lo = -2.0, y_hi = 2.0;
  double cell = 0.02;
};

// A column of ground from `bottom` (TerrainView) up to `top` [m].
struct TerrainBox {
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  double top = 0;
};

struct TerrainView {
  std::string name;
  double bottom = 0.0;               // below the lowest surface in the region [m]
  std::vector<TerrainBox> boxes;     // cover the region, without overlap
  std::vector<TerrainBox> compliant; // the soft patches, clipped to the region; top = the surface at their centre
};

// Throws std::invalid_argument for a region of no cells or more than 4 million.
TerrainView terrainView(const WorldConfig& world, const TerrainRegion& region = {});

nlohmann::json toJson(const TerrainView& terrain);
nlohmann::json terrainJsonSchema();

}  // namespace walknet::viewer
