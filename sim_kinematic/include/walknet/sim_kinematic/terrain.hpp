#pragma once
// The ground: the plane z = 0 with boxes standing on it (world frame).

#include <Eigen/Core>

#include <vector>

#include "walknet/sim_kinematic/world_config.hpp"

namespace walknet {

class Terrain {
 public:
  explicit Terrain(std::vector<Block> blocks = {}) : blocks_(std::move(blocks)) {}

  // Height of the surface under (x, y): the highest block covering it, else 0 [m].
  double surfaceHeight(double x, double y) const;
  // True if `point` is inside a block, deeper than `margin` below its faces and top (a
  // negative margin grows the block: a point on a face counts as inside).
  bool insideBlock(const Eigen::Vector3d& point, double margin) const;
  // The block `point` is inside (as insideBlock), or nullptr.
  const Block* blockContaining(const Eigen::Vector3d& point, double margin) const;
  // True if the segment a-b passes through the interior of a block shrunk by `margin`.
  bool segmentHitsBlock(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin) const;

  const std::vector<Block>& blocks() const { return blocks_; }

 private:
  std::vector<Block> blocks_;
};

}  // namespace walknet
