#pragma once
// The ground (world frame): a floor, sloped by full-width ramps, and columns standing on it
// — blocks, the levels between full-width steps, random tiles (world_config.hpp). The
// surface is the highest column over a point, else the floor; nothing overhangs, and only
// the floor is inclined.

#include <Eigen/Core>

#include <optional>
#include <vector>

#include "walknet/scenario/scenario.hpp"

namespace walknet {

class Terrain {
 public:
  // The floor is the lowest level the steps give (0 without steps below it); the levels
  // above it become full-width columns, and each tile field is kept as a grid.
  explicit Terrain(std::vector<Block> blocks = {}, const std::vector<GroundStep>& steps = {},
                   const std::vector<TileField>& tiles = {}, std::vector<Ramp> ramps = {});

  // Height of the surface under (x, y): the highest column covering it (its edges
  // included), else the floor there [m].
  double surfaceHeight(double x, double y) const;
  // Height of the floor under (x, y): its level raised or lowered by the ramps [m].
  double floorHeight(double x, double y) const;
  // The floor's level where no ramp has raised or lowered it [m].
  double floor() const { return floor_; }
  const std::vector<Ramp>& ramps() const { return ramps_; }
  // Every column standing on the floor: the blocks, the levels the steps raise above it,
  // each tile (for a world that builds its ground from them: sim_mujoco).
  std::vector<Block> columns() const;
  // True if `point` is inside a column, deeper than `margin` below its faces and top (a
  // negative margin grows the column: a point on a face counts as inside).
  bool insideBlock(const Eigen::Vector3d& point, double margin) const;
  // True if the segment a-b passes through the interior of a column shrunk by `margin`.
  bool segmentHitsBlock(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin) const;

  // A point moving from `from` to `to` that would pass into a column (grown by `margin`)
  // stops on the face it enters by, and may slide along it: the stop is `to` with its
  // coordinate across that face put on the face. Over all columns, the first side face
  // the segment enters — also a column crossed within one step. A point coming down onto
  // a top is not stopped (it lands there). A `from` already inside a column (the body
  // carried the point in) leaves it by the nearest face, the top included.
  struct FaceStop {
    Eigen::Vector3d point;   // on the face [m]
    Eigen::Vector3d normal;  // the face's outward unit normal
  };
  std::optional<FaceStop> stopAtFace(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double margin) const;

 private:
  struct TileGrid {
    TileField field;
    int nx = 0, ny = 0;
    std::vector<double> tops;  // row by row along x
    Block cell(int i, int j) const;
  };
  // Calls visit(column) for every block, and every tile whose cell meets the xy box
  // [lo, hi] or is next to it, until visit returns true; returns whether one did.
  template <class Visit>
  bool anyColumnNear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, Visit visit) const;

  double floor_ = 0.0;
  std::vector<Block> blocks_;
  std::vector<TileGrid> grids_;
  std::vector<Ramp> ramps_;
};

}  // namespace walknet
