#include "walknet/leg_agent/ground_plane.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "walknet/legs.hpp"

namespace walknet {
namespace {

struct PlaneFit {
  Eigen::Vector3d coefficients;  // c, a, b of z = c + a·x + b·y
  double squared_residual = 0.0;
};

// Least squares over the feet other than `left_out` (none: -1).
std::optional<PlaneFit> fitPlane(const std::vector<Eigen::Vector3d>& feet, int left_out) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  int used = 0;
  for (int i = 0; i < static_cast<int>(feet.size()); ++i) {
    if (i == left_out) continue;
    const Eigen::Vector3d row(1.0, feet[std::size_t(i)].x(), feet[std::size_t(i)].y());
    normal += row * row.transpose();
    rhs += row * feet[std::size_t(i)].z();
    ++used;
  }
  // Feet on one line (or fewer than three) leave the tilt across it open.
  if (used < 3 || !(std::abs(normal.determinant()) > 1e-9)) return std::nullopt;
  PlaneFit fit;
  fit.coefficients = normal.ldlt().solve(rhs);
  for (int i = 0; i < static_cast<int>(feet.size()); ++i) {
    if (i == left_out) continue;
    const Eigen::Vector3d& p = feet[std::size_t(i)];
    const double r = p.z() - fit.coefficients.dot(Eigen::Vector3d(1.0, p.x(), p.y()));
    fit.squared_residual += r * r;
  }
  if (!fit.coefficients.allFinite()) return std::nullopt;
  return fit;
}

}  // namespace

std::optional<double> heightBelowOthersPlane(const Eigen::Vector3d& foot, const std::vector<Eigen::Vector3d>& other_feet) {
  std::optional<PlaneFit> best;
  if (other_feet.size() + 1 < kLegCount) {
    best = fitPlane(other_feet, -1);
  } else {
    // The plane most of the six feet agree on: of the six planes through five of them, the
    // one they fit best. A leg that reads wrong, this one or another, is the one left out.
    // Not among the others alone: three feet of one side stand nearly in a row, and that
    // row with any one foot of the other side fits a plane exactly, the wrong one too.
    std::vector<Eigen::Vector3d> feet = other_feet;
    feet.push_back(foot);
    for (int left_out = 0; left_out < static_cast<int>(feet.size()); ++left_out) {
      const auto fit = fitPlane(feet, left_out);
      if (fit && (!best || fit->squared_residual < best->squared_residual)) best = fit;
    }
  }
  if (!best) return std::nullopt;
  return best->coefficients.dot(Eigen::Vector3d(1.0, foot.x(), foot.y())) - foot.z();
}

}  // namespace walknet
