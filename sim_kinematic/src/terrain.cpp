#include "walknet/sim_kinematic/terrain.hpp"

#include <algorithm>
#include <cmath>

namespace walknet {

double Terrain::surfaceHeight(double x, double y) const {
  double z = 0.0;
  for (const Block& b : blocks_)
    if (b.coversXY(x, y)) z = std::max(z, b.height);
  return z;
}

const Block* Terrain::blockContaining(const Eigen::Vector3d& p, double margin) const {
  for (const Block& b : blocks_)
    if (p.x() > b.x_lo + margin && p.x() < b.x_hi - margin && p.y() > b.y_lo + margin && p.y() < b.y_hi - margin &&
        p.z() < b.height - margin)
      return &b;
  return nullptr;
}

bool Terrain::insideBlock(const Eigen::Vector3d& point, double margin) const {
  return blockContaining(point, margin) != nullptr;
}

std::optional<Terrain::FaceStop> Terrain::stopAtSideFace(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                                         double margin) const {
  const Block* b = blockContaining(to, -margin);
  if (b == nullptr || from.z() >= b->height + margin) return std::nullopt;
  // The four side faces as (axis, plane, outward sign).
  struct Face {
    int axis;
    double plane;
    double sign;
  };
  const Face faces[4] = {{0, b->x_lo - margin, -1}, {0, b->x_hi + margin, +1}, {1, b->y_lo - margin, -1},
                         {1, b->y_hi + margin, +1}};
  const Face* best = nullptr;
  double best_outside = -1e300;
  for (const Face& f : faces) {
    // How far `from` is outside this face; for a `from` inside, minus its depth behind it.
    const double outside = f.sign * (from[f.axis] - f.plane);
    if (outside > best_outside) {
      best_outside = outside;
      best = &f;
    }
  }
  FaceStop stop{to, Eigen::Vector3d::Zero()};
  stop.point[best->axis] = best->plane;
  stop.normal[best->axis] = best->sign;
  return stop;
}

bool Terrain::segmentHitsBlock(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin) const {
  const Eigen::Vector3d d = b - a;
  for (const Block& box : blocks_) {
    // Slab test: the parameter interval [t0, t1] of the segment inside all three slabs.
    const Eigen::Vector3d lo(box.x_lo + margin, box.y_lo + margin, -1e9);
    const Eigen::Vector3d hi(box.x_hi - margin, box.y_hi - margin, box.height - margin);
    double t0 = 0.0, t1 = 1.0;
    bool hit = true;
    for (int k = 0; k < 3 && hit; ++k) {
      if (std::abs(d[k]) < 1e-15) {
        hit = a[k] > lo[k] && a[k] < hi[k];
      } else {
        double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        hit = t0 < t1;
      }
    }
    if (hit) return true;
  }
  return false;
}

}  // namespace walknet
