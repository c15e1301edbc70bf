#pragma once
// One randomised episode of the robustness benchmark (docs/robustness.md): a start posture,
// a reference profile, disturbances and a ground, drawn from a seed. An episode *is* a
// scenario file (docs/simulator.md) and a robot file: the benchmark runs the text it
// writes, so a failing episode replays with `./scripts/walk --scenario` exactly as it ran.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "walknet/body_supervisor/setpoint_profile.hpp"
#include "walknet/kinematics/geometry.hpp"
#include "walknet/leg_agent/parameters.hpp"
#include "walknet/legs.hpp"
#include "walknet/scenario/scenario.hpp"

namespace walknet::robustness {

// How the start posture is drawn. Step positions: 0 = PEP, 1 = AEP of the controller's
// unshifted step (config/controller.yaml, step.aep_x and step_length).
enum class StartKind {
  Uniform,     // every foot at its own step position in [0, 1]
  SameStep,    // all feet at one step position in [0, 1] (e.g. all at mid-step)
  TripodLike,  // L1 R2 L3 at one step position, R1 L2 R3 half a step away
  Workspace,   // every foot anywhere in its reach: [-0.35, 1.1] along, ±3 cm across
};
std::string toString(StartKind kind);

// The ground under the episode. Tiles, steps and ramps (issue #13) leave the start flat: a
// square from 0.5 m behind the body to 0.7 m ahead and 0.6 m to each side; a slope does not.
enum class GroundKind {
  Flat,
  Compliant,  // everywhere: feet sink 2 cm and drift
  Tiles,      // random tiles of 0.1-0.3 m, tops in [0, terrain_height]
  Steps,      // full-width steps up or down by 0.5-1 x terrain_height every 0.8-1.5 m, levels within ±2 x
  Ramps,      // ahead of the start: full-width ramps up or down by 0.5-1 x terrain_height over 0.8-1.5 m,
              // between level stretches of 0.5-1 m, levels within ±2 x (only with --ground ramps)
  Slope,      // the start too: one plane rising in a random direction by a gradient (rise per metre)
              // in [0, terrain_height], 1.8 m each way (less above 0.28), level beyond (--ground slope);
              // the body starts level, 0-6 cm above step.body_height
};
std::string toString(GroundKind kind);
// Which grounds the episodes draw from (walknet_robustness --ground).
enum class GroundMix {
  FlatOrCompliant,  // "mixed": flat or compliant (compliant_probability)
  TilesOrSteps,     // "uneven": tiles or steps, half each
};

// The envelope episodes are drawn from (issue #12, "An episode draws").
struct EpisodeRanges {
  double duration_s = 30.0;
  double v_ref_min = 0.02, v_ref_max = 0.5;  // [m/s]
  double yaw_rate_max = 0.5;                 // |yaw_rate_ref| [rad/s]
  double min_turn_radius = 0.5;              // v_ref / |yaw_rate_ref| >= this [m]
  double segment_min_s = 3.0, segment_max_s = 8.0;  // a reference is held, or ramped to, this long
  double ramp_probability = 0.4;     // the next reference is reached by a ramp, else a step
  double stop_probability = 0.12;    // a segment is a stand (walking_on false), 1-3 s
  double standing_start_probability = 0.2;  // walking_on false for the first 1-2.5 s
  double pull_probability = 0.3;     // one pull while walking, 0.2-1 s at up to pull_speed_max
  double pull_speed_max = 0.1;       // [m/s]
  double block_stance_probability = 0.3;  // one leg's joints frozen in stance for 0.5-2 s
  double geometry_change_probability = 0.3;  // one leg's segments each scaled by 1 ± 0.2
  double geometry_change_max = 0.2;
  double compliant_probability = 0.5;
  GroundMix ground_mix = GroundMix::FlatOrCompliant;
  // When set, every episode has this ground (e.g. the CI subset runs both grounds).
  std::optional<GroundKind> ground;
  double terrain_height = 0.05;  // of tiles, steps and ramps [m]
  // Held-reference episodes (walknet_robustness --held): one reference from a walking start
  // to the end, no stands and no disturbances, lasting at least duration_s and long enough
  // for held_strokes stance strokes of a step length at v_ref, so that the gait can be
  // judged after every leg's fifth step (the gait claims of issue #12).
  bool held_reference = false;
  double held_strokes = 10.0;
};

struct Disturbances {
  std::optional<BodyPull> pull;
  std::optional<LegWindow> block_stance;
  std::optional<LegId> changed_leg;            // the world's leg differs from the nominal one
  std::array<double, 3> segment_scale{1, 1, 1};  // coxa, femur, tibia of changed_leg
};

struct Episode {
  std::string id;  // "<seed set>-<index>", also the scenario's name
  std::uint64_t seed = 0;
  double duration_s = 30.0;
  bool held_reference = false;  // drawn with EpisodeRanges::held_reference
  StartKind start_kind = StartKind::Uniform;
  std::array<double, kLegCount> start_step_position{};  // as drawn, L1..R3
  GroundKind ground = GroundKind::Flat;
  double terrain_height = 0.0;  // of tiles, steps or ramps [m]
  std::vector<Setpoint> profile;
  Disturbances disturbances;
  std::string scenario_yaml;  // the scenario file; names `robot_file_name` as its robot
  std::string robot_yaml;     // the world's robot (the nominal one unless a leg changed)
  std::string robot_file_name;
};

// Draws episode `index` of `seed_set` (reproducible: the same arguments, the same episode).
// The start posture is redrawn until the world can stand in it. `nominal` is the robot the
// controller knows; `nominal_robot_yaml` its file's text.
Episode drawEpisode(const std::string& seed_set, int index, const EpisodeRanges& ranges,
                    const ControllerParameters& controller, const RobotGeometry& nominal,
                    const std::string& nominal_robot_yaml);

// The scenario (world and profile) and robot an episode's text describes, as the programs
// read them.
struct EpisodeSetup {
  WorldConfig world;
  SetpointProfile profile;
  RobotGeometry world_robot;
};
EpisodeSetup parseEpisode(const Episode& episode);

// Writes <dir>/<id>.yaml and <dir>/<robot_file_name>; returns the scenario's path.
std::string writeEpisode(const Episode& episode, const std::string& dir);

}  // namespace walknet::robustness
