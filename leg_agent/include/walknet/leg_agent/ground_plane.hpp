#pragma once
// Where the other legs' feet say this leg's foot should stand: the height calibration's
// reference (LegController, docs/controller.md "Per tick").

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace walknet {

// The height, at `foot`'s (x, y), of the ground plane z = c + a·x + b·y of the feet (all in
// the body frame), minus foot.z: how far this foot reads below the ground the others stand
// on. A common slope or a body standing higher or lower than it should cancels; what is
// left is this leg's own disagreement (a leg whose geometry differs from its nominal one).
// With all five other feet on the ground the plane is the one through five of the six
// that fits them best, so that one leg that reads wrong — this one or another — is left
// out and tilts it not at all; with three or four, the least-squares plane of the others.
// Empty with fewer than three feet or feet on one line.
std::optional<double> heightBelowOthersPlane(const Eigen::Vector3d& foot, const std::vector<Eigen::Vector3d>& other_feet);

}  // namespace walknet
