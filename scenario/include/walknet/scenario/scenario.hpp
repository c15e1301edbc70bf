#pragma once
// The world a KinematicWorld simulates, as a scenario file describes it
// (config/scenarios/*.yaml, documented in docs/simulator.md): time step, starting posture,
// terrain and the disturbances of the paper's experiments (Cruse et al. 1998, p. 635:
// obstacles, compliant substrate, a clamped tarsus, a leg stopped in stance, a pull).

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "walknet/legs.hpp"

namespace walknet {

class ConfigNode;

// [from, to) in simulated seconds.
struct TimeWindow {
  double from = 0.0;
  double to = 0.0;
  bool contains(double t) const { return t >= from && t < to; }
};

// How far the world reaches from the origin in x and y: what "full width" means [m].
constexpr double kWorldExtent = 1000.0;

// An axis-aligned column from the bottom of the world up to its top, z = height (world
// frame, where the ground the robot starts on is z = 0) [m]: a block, a platform, a
// segment between two steps, a tile. Nothing overhangs.
struct Block {
  double x_lo = 0.0, x_hi = 0.0;
  double y_lo = 0.0, y_hi = 0.0;
  double height = 0.0;
  bool coversXY(double x, double y) const { return x >= x_lo && x <= x_hi && y >= y_lo && y <= y_hi; }
};

// A full-width step: from x on (to the next step), the ground is at z (world frame; the
// ground before the first step is at z = 0) [m]. Up or down; a platform is two steps.
struct GroundStep {
  double x = 0.0;
  double z = 0.0;
};

// A full-width ramp: the floor rises by `rise` (< 0: falls), linearly over [from, to]
// along x (or, with along_y, along y), and stays risen beyond `to`. Ramps add up, and
// columns stand at their own heights above them: a slope of the floor, not a column [m].
struct Ramp {
  bool along_y = false;
  double from = 0.0, to = 0.0;
  double rise = 0.0;
  double heightAt(double x, double y) const {
    const double s = along_y ? y : x;
    return rise * (s <= from ? 0.0 : s >= to ? 1.0 : (s - from) / (to - from));
  }
};
// Steeper ramps than this (rise over run) are an error: the kinematic world has no slipping.
constexpr double kMaxRampSlope = 1.0;

// Random tiles: the region [x_lo, x_hi] x [y_lo, y_hi] cut into squares of side `size`
// from its low corner (the last row and column cut at the region's edge), each a column
// whose top z is drawn uniformly from [height_lo, height_hi] (world frame) by
// PortableRandom(seed), row by row along x: the same tiles on every platform [m].
struct TileField {
  double x_lo = 0.0, x_hi = 0.0;
  double y_lo = 0.0, y_hi = 0.0;
  double size = 0.1;
  double height_lo = 0.0, height_hi = 0.0;
  std::uint64_t seed = 1;
};
// More tiles than this in one field are an error (a hostile file could ask for billions).
constexpr double kMaxTilesPerField = 1e6;

// Soft ground: a stance foot inside sinks at sink_rate down to max_sink below the surface
// and wanders in x, y, so that leg speeds vary unpredictably. The wander's velocity is an
// Ornstein-Uhlenbeck process with correlation time kDriftCorrelationTime, starting at rest
// at touch-down: over seconds the foot spreads like a random walk of drift * sqrt(t), but
// its velocity is a property of the ground, not of the tick. (A random walk of
// drift * sqrt(dt) per tick, the first model here, shook a foot at drift / sqrt(dt): ten
// times the drift per tick at 100 Hz, and faster the higher the world's rate.)
inline constexpr double kDriftCorrelationTime = 0.1;  // [s], about a tenth of a slow stance
struct CompliantPatch {
  double x_lo = 0.0, x_hi = 0.0;
  double y_lo = 0.0, y_hi = 0.0;
  double sink_rate = 0.0;  // [m/s]
  double max_sink = 0.0;   // [m]
  double drift = 0.0;      // [m/sqrt(s)]
  bool coversXY(double x, double y) const { return x >= x_lo && x <= x_hi && y >= y_lo && y <= y_hi; }
};

struct LegWindow {
  LegId leg = LegId::L1;
  TimeWindow window;
};

// The body is displaced at `velocity` (world frame) during the window; the stance legs
// follow passively, as when the experimenter tugs at the animal.
struct BodyPull {
  TimeWindow window;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // [m/s]
};

// Standing start: each foot relative to its own leg insertion, body frame [m]. The x
// offsets are staggered so that not all legs reach their PEP at once.
struct StartPosture {
  double height = 0.20;        // foot z = -height
  double stance_width = 0.243; // |y| offset of the foot from the insertion
  std::array<double, kLegCount> foot_x = {0.104, 0.008, -0.136, 0.016, 0.072, -0.064};  // L1 L2 L3 R1 R2 R3
};

struct WorldConfig {
  std::string name = "flat";
  std::string description = "Flat ground, standing start.";
  std::string robot_file;         // robot geometry YAML, already resolved; empty = defaultRobotFile()
  double dt = 0.01;               // world step [s] (controller at 100 Hz)
  std::uint64_t seed = 1;         // of the compliant-ground noise
  double max_joint_speed = 6.2;   // |commanded joint velocity| cap [rad/s]
  double lift_off_height = 0.005; // a stance foot commanded this far above its ground point lifts off [m]
  double leg_compliance = 0.02;   // travel of each leg's tarsus spring, up and down (docs/simulator.md) [m]
  StartPosture start;
  std::vector<Block> blocks;      // as the scenario gives them; a block without y is full width
  std::vector<GroundStep> steps;  // by increasing x
  std::vector<Ramp> ramps;
  std::vector<TileField> tiles;
  std::vector<CompliantPatch> compliant;
  std::vector<LegWindow> clamp_foot;    // the tarsus cannot leave the ground
  std::vector<LegWindow> block_stance;  // the leg's joints are frozen while it stands
  std::vector<BodyPull> pull;
};

// Reads a scenario (format: config/scenarios/flat.yaml). The sections other programs read
// (supervisor, controller, run, expect) are skipped; any other unknown key is an error.
// A relative `robot:` path is resolved against the directory of the scenario file.
WorldConfig worldConfigFrom(const ConfigNode& root);
// Loads a scenario file; throws ConfigError naming the file, field and problem.
WorldConfig loadScenario(const std::string& file);
// The same from text, for tests; `origin` names it in errors.
WorldConfig parseScenario(const std::string& yaml_text, const std::string& origin);

// config/robots/stick_insect.yaml of this source tree.
std::string defaultRobotFile();

}  // namespace walknet
