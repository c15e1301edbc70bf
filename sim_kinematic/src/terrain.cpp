#include "walknet/sim_kinematic/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "walknet/sim_kinematic/portable_random.hpp"

namespace walknet {
namespace {

// Columns reach down below every floor (a floor is at least -1 m).
constexpr double kBelowEverything = -1e9;

Eigen::Vector2d xyMin(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.head<2>().cwiseMin(b.head<2>()); }
Eigen::Vector2d xyMax(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.head<2>().cwiseMax(b.head<2>()); }

}  // namespace

Terrain::Terrain(std::vector<Block> blocks, const std::vector<GroundStep>& steps, const std::vector<TileField>& tiles,
                 std::vector<Ramp> ramps)
    : blocks_(std::move(blocks)), ramps_(std::move(ramps)) {
  // Steps: the level before the first is 0; each level runs to the next step's x.
  for (const GroundStep& step : steps) floor_ = std::min(floor_, step.z);
  double from = -kWorldExtent, level = 0.0;
  for (std::size_t k = 0; k <= steps.size(); ++k) {
    const double to = k < steps.size() ? steps[k].x : kWorldExtent;
    if (level > floor_ && to > from) blocks_.push_back({from, to, -kWorldExtent, kWorldExtent, level});
    if (k < steps.size()) from = steps[k].x, level = steps[k].z;
  }
  for (const TileField& field : tiles) {
    TileGrid grid{field, int(std::ceil((field.x_hi - field.x_lo) / field.size)),
                  int(std::ceil((field.y_hi - field.y_lo) / field.size)), {}};
    PortableRandom random(field.seed);
    grid.tops.resize(std::size_t(grid.nx) * std::size_t(grid.ny));
    for (double& top : grid.tops) top = random.uniform(field.height_lo, field.height_hi);
    grids_.push_back(std::move(grid));
  }
}

Block Terrain::TileGrid::cell(int i, int j) const {
  const double x = field.x_lo + i * field.size, y = field.y_lo + j * field.size;
  return {x, std::min(x + field.size, field.x_hi), y, std::min(y + field.size, field.y_hi),
          tops[std::size_t(j) * std::size_t(nx) + std::size_t(i)]};
}

std::vector<Block> Terrain::columns() const {
  std::vector<Block> all = blocks_;
  for (const TileGrid& grid : grids_)
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) all.push_back(grid.cell(i, j));
  return all;
}

template <class Visit>
bool Terrain::anyColumnNear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, Visit visit) const {
  for (const Block& b : blocks_)
    if (visit(b)) return true;
  for (const TileGrid& grid : grids_) {
    const TileField& f = grid.field;
    // One cell more on each side: a point on a shared edge belongs to both cells.
    auto first = [&](double v, double origin, int n) {
      return std::clamp(int(std::floor((v - origin) / f.size)) - 1, 0, n);
    };
    auto last = [&](double v, double origin, int n) {
      return std::clamp(int(std::floor((v - origin) / f.size)) + 1, -1, n - 1);
    };
    if (hi.x() < f.x_lo - f.size || lo.x() > f.x_hi + f.size || hi.y() < f.y_lo - f.size || lo.y() > f.y_hi + f.size)
      continue;
    for (int j = first(lo.y(), f.y_lo, grid.ny); j <= last(hi.y(), f.y_lo, grid.ny); ++j)
      for (int i = first(lo.x(), f.x_lo, grid.nx); i <= last(hi.x(), f.x_lo, grid.nx); ++i)
        if (visit(grid.cell(i, j))) return true;
  }
  return false;
}

double Terrain::floorHeight(double x, double y) const {
  double z = floor_;
  for (const Ramp& r : ramps_) z += r.heightAt(x, y);
  return z;
}

double Terrain::surfaceHeight(double x, double y) const {
  double z = floorHeight(x, y);
  const Eigen::Vector2d p(x, y);
  anyColumnNear(p, p, [&](const Block& b) {
    if (b.coversXY(x, y)) z = std::max(z, b.height);
    return false;
  });
  return z;
}

bool Terrain::insideBlock(const Eigen::Vector3d& p, double margin) const {
  return anyColumnNear(p.head<2>(), p.head<2>(), [&](const Block& b) {
    return p.x() > b.x_lo + margin && p.x() < b.x_hi - margin && p.y() > b.y_lo + margin && p.y() < b.y_hi - margin &&
           p.z() < b.height - margin;
  });
}

std::optional<Terrain::FaceStop> Terrain::stopAtFace(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                                     double margin) const {
  auto stopOn = [&](int axis, double plane, double outward) {
    FaceStop stop{to, Eigen::Vector3d::Zero()};
    stop.point[axis] = plane;
    stop.normal[axis] = outward;
    return stop;
  };
  const Eigen::Vector2d grow = Eigen::Vector2d::Constant(margin);
  std::optional<FaceStop> inside;
  anyColumnNear(from.head<2>() - grow, from.head<2>() + grow, [&](const Block& b) {
    const Eigen::Vector3d lo(b.x_lo - margin, b.y_lo - margin, kBelowEverything);
    const Eigen::Vector3d hi(b.x_hi + margin, b.y_hi + margin, b.height + margin);
    if (!((from.array() > lo.array()).all() && (from.array() < hi.array()).all())) return false;
    // Already inside: out by the face it is least deep behind (the bottom is the ground).
    int axis = 2;
    double outward = +1, depth = hi.z() - from.z();
    for (int k = 0; k < 2; ++k) {
      if (from[k] - lo[k] < depth) depth = from[k] - lo[k], axis = k, outward = -1;
      if (hi[k] - from[k] < depth) depth = hi[k] - from[k], axis = k, outward = +1;
    }
    inside = stopOn(axis, outward < 0 ? lo[axis] : hi[axis], outward);
    return true;
  });
  if (inside) return inside;
  // Slab test of the segment against each column: the face entered last is the one it
  // enters by; the earliest such entry over all columns stops the point.
  const Eigen::Vector3d d = to - from;
  std::optional<FaceStop> first;
  double first_t = 2.0;
  anyColumnNear(xyMin(from, to) - grow, xyMax(from, to) + grow, [&](const Block& b) {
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
    if (!hit || (axis != 0 && axis != 1) || t_in >= first_t) return false;  // axis 2: down onto the top
    first_t = t_in;
    const double outward = d[axis] > 0 ? -1.0 : +1.0;
    first = stopOn(axis, outward < 0 ? lo[axis] : hi[axis], outward);
    return false;
  });
  return first;
}

bool Terrain::segmentHitsBlock(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double margin) const {
  const Eigen::Vector3d d = b - a;
  return anyColumnNear(xyMin(a, b), xyMax(a, b), [&](const Block& box) {
    // Slab test: the parameter interval [t0, t1] of the segment inside all three slabs.
    const Eigen::Vector3d lo(box.x_lo + margin, box.y_lo + margin, kBelowEverything);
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
    return hit;
  });
}

}  // namespace walknet
