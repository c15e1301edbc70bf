#pragma once
// The two pictures of a run, as SVG text (no plotting library):
// - the gait diagram in the style of Cruse et al. 1998, Fig. 1: six traces L1 L2 L3 R1 R2
//   R3 from top to bottom, time to the right, black bars = swing;
// - the trajectory in the style of Fig. 6: top view of the body's path with its outline
//   now and then and the feet drawn only while they are on the ground, and a side view
//   (x against z) underneath, both at one scale.

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

#include "walknet/analysis/gait_timeline.hpp"
#include "walknet/analysis/run_record.hpp"
#include "walknet/kinematics/geometry.hpp"

namespace walknet::analysis {

struct GaitDiagramOptions {
  double window_s = 10.0;  // the last window_s seconds of the run are drawn
  double width_px = 1000.0;
};

std::string gaitDiagramSvg(const GaitTimeline& timeline, const GaitDiagramOptions& options);

// A foot on the ground in the world, at one tick.
struct FootPoint {
  double time_s = 0.0;
  Eigen::Vector3d world = Eigen::Vector3d::Zero();
};

// World positions of every stance foot (ground contact in LEG_SENSOR), from the body pose
// and the forward kinematics of the leg's measured angles; one point per leg at most every
// min_interval_s of a stance phase (the first sample of each stance phase is always kept).
std::array<std::vector<FootPoint>, kLegCount> stanceFootPoints(const RunRecord& record, const RobotGeometry& robot,
                                                               double min_interval_s);

struct TrajectoryOptions {
  double width_px = 1000.0;
  double foot_interval_s = 0.05;     // spacing of the foot dots within a stance phase
  // The body outline is drawn at the start, at the end, and whenever the body has moved
  // this many body lengths since the last one (none pile up while it stands).
  double outline_spacing_body_lengths = 0.5;
};

std::string trajectorySvg(const RunRecord& record, const RobotGeometry& robot, const TrajectoryOptions& options);

// Colour of a leg in the pictures (also used for the legend).
const char* legColour(LegId leg);

}  // namespace walknet::analysis
