#pragma once
// The ground: the plane z = 0 with boxes standing on it (world frame).

#include <Eigen/Core>

#include <optional>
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

  // A point moving from `from` to `to` that would pass into a block (grown by `margin`)
  // stops on the face it enters by, and may slide along it: the stop is `to` with its
  // coordinate across that face put on the face. Over all blocks, the first side face
  // the segment enters — also a block crossed within one step. A point coming down onto
  // a top is not stopped (it lands there). A `from` already inside a block (the body
  // carried the point in) leaves it by the nearest face, the top included.
  struct FaceStop {
    Eigen::Vector3d point;   // on the face [m]
    Eigen::Vector3d normal;  // the face's outward unit normal
  };
  std::optional<FaceStop> stopAtFace(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double margin) const;

  const std::vector<Block>& blocks() const { return blocks_; }

 private:
  std::vector<Block> blocks_;
};

}  // namespace walknet
