#include "walknet/sim_kinematic/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

std::optional<Terrain::FaceStop> Terrain::stopAtFace(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                                     double margin) const {
  constexpr double kBelowEverything = -1e9;
  auto stopOn = [&](int axis, double plane, double outward) {
    FaceStop stop{to, Eigen::Vector3d::Zero()};
    stop.point[axis] = plane;
    stop.normal[axis] = outward;
    return stop;
  };
  for (const Block& b : blocks_) {
    const Eigen::Vector3d lo(b.x_lo - margin, b.y_lo - margin, kBelowEverything);
    const Eigen::Vector3d hi(b.x_hi + margin, b.y_hi + margin, b.height + margin);
    if (!((from.array() > lo.array()).all() && (from.array() < hi.array()).all())) continue;
    // Already inside: out by the face it is least deep behind (the bottom is the ground).
    int axis = 2;
    double outward = +1, depth = hi.z() - from.z();
    for (int k = 0; k < 2; ++k) {
      if (from[k] - lo[k] < depth) depth = from[k] - lo[k], axis = k, outward = -1;
      if (hi[k] - from[k] < depth) depth = hi[k] - from[k], axis = k, outward = +1;
    }
    return stopOn(axis, outward < 0 ? lo[axis] : hi[axis], outward);
  }
  // Slab test of the segment against each block: the face entered last is the one it
  // enters by; the earliest such entry over all blocks stops the point.
  const Eigen::Vector3d d = to - from;
  std::optional<FaceStop> first;
  double first_t = 2.0;
  for (const Block& b : blocks_) {
    const Eigen::Vector3d lo(b.x_lo - margin, b.y_lo - margin, kBelowEverything);
    const Eigen::Vector3d hi(b.x_hi + margin, b.y_hi + margin, b.height + margin);
    // A point on a face (where the last stop put it) pressing inwards enters at t = 0.
    double t_in = -std::numeric_limits<double>::infinity(), t_out = 1.0;
    int axis = -1;
    bool hit = true;
    for (int k = 0; k < 3 && hit; ++k) {
      if (std::abs(d[k]) < 1e-15) {
        hit = from[k] > lo[k] && from[k] < hi[k];
        continue;
      }
      const double ta = (lo[k] - from[k]) / d[k], tb = (hi[k] - from[k]) / d[k];
      if (std::min(ta, tb) > t_in) t_in = std::min(ta, tb), axis = k;
      t_out = std::min(t_out, std::max(ta, tb));
    }
    hit = hit && t_in >= 0.0 && t_in < t_out;
    if (!hit || (axis != 0 && axis != 1) || t_in >= first_t) continue;  // axis 2: down onto the top
    first_t = t_in;
    const double outward = d[axis] > 0 ? -1.0 : +1.0;
    first = stopOn(axis, outward < 0 ? lo[axis] : hi[axis], outward);
  }
  return first;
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
