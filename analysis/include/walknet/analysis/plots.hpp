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

// A foot in the world, at one tick.
struct FootPoint {
  double time_s = 0.0;
  Eigen::Vector3d world = Eigen::Vector3d::Zero();
};

// On the ground (ground contact in LEG_SENSOR) or off it.
enum class FootPhase { Stance, Swing };

// World positions of every foot in `phase`, from the body pose and the forward kinematics
// of the leg's measured angles; one point per leg at most every min_interval_s of a phase
// (the first sample of each phase is always kept).
std::array<std::vector<FootPoint>, kLegCount> footPoints(const RunRecord& record, const RobotGeometry& robot,
                                                         FootPhase phase, double min_interval_s);

struct TrajectoryOptions {
  double width_px = 1000.0;
  double foot_interval_s = 0.05;     // spacing of the foot dots within a stance phase
  // The body outline is drawn at the start, at the end, and whenever the body has moved
  // this many body lengths since the last one (none pile up while it stands).
  double outline_spacing_body_lengths = 0.5;
};

std::string trajectorySvg(const RunRecord& record, const RobotGeometry& robot, const TrajectoryOptions& options);

// (time [s], height [m]) above the world's ground plane of every foot, per leg, and of the
// underside of the body (its origin's z less robot.body.rest_height).
struct FootHeightTraces {
  std::array<std::vector<Eigen::Vector2d>, kLegCount> feet;
  std::vector<Eigen::Vector2d> body_underside;
};
FootHeightTraces footHeightTraces(const RunRecord& record, const RobotGeometry& robot);

struct FootHeightOptions {
  double width_px = 1000.0;
  double height_px = 300.0;
};

// footHeightTraces against time, one line per leg and the body's underside dashed: a foot
// above that line was lifted higher than the body clearance (an obstacle's avoidance).
std::string footHeightSvg(const RunRecord& record, const RobotGeometry& robot, const FootHeightOptions& options);

// Colour of a leg in the pictures (also used for the legend).
const char* legColour(LegId leg);

}  // namespace walknet::analysis
