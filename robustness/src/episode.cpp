#include "walknet/robustness/episode.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "walknet/config_file.hpp"
#include "walknet/kinematics/angles.hpp"
#include "walknet/sim_kinematic/kinematic_world.hpp"
#include "walknet/sim_kinematic/portable_random.hpp"

namespace walknet::robustness {
namespace {

// Episode `index` of `seed_set`'s generator: the set's name hashed with FNV-1a (the same
// on every platform) and the index.
PortableRandom drawFor(const std::string& seed_set, int index) {
  std::uint32_t name_hash = 2166136261u;
  for (unsigned char c : seed_set) name_hash = (name_hash ^ c) * 16777619u;
  std::seed_seq seq{name_hash, std::uint32_t(index), 0x5eedu};
  return PortableRandom(seq);
}

// Values are drawn on a grid of 1/per_unit so that the scenario text, read back, is exactly
// what was drawn (k / per_unit is the double nearest to the decimal, as the reader's is).
double onGrid(double x, double per_unit) { return std::round(x * per_unit) / per_unit; }

constexpr double kMaxHeldDuration = 600.0;  // a held-reference episode at the slowest v_ref [s]

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", x);
  return text;
}

std::array<double, kLegCount> drawStepPositions(StartKind kind, PortableRandom& draw) {
  std::array<double, kLegCount> s{};
  switch (kind) {
    case StartKind::Uniform:
      for (double& x : s) x = draw.uniform(0, 1);
      break;
    case StartKind::SameStep:
      s.fill(draw.uniform(0, 1));
      break;
    case StartKind::TripodLike: {
      const double a = draw.uniform(0, 1), b = std::fmod(a + 0.5, 1.0);
      for (LegId leg : kAllLegs) s[index(leg)] = (leg == LegId::L1 || leg == LegId::R2 || leg == LegId::L3) ? a : b;
      break;
    }
    case StartKind::Workspace:
      for (double& x : s) x = draw.uniform(-0.35, 1.1);
      break;
  }
  return s;
}

// Walking intervals of a profile, [from, to), clipped to the episode.
std::vector<TimeWindow> walkingIntervals(const std::vector<Setpoint>& profile, double duration) {
  std::vector<TimeWindow> out;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const double end = i + 1 < profile.size() ? profile[i + 1].time : duration;
    if (!profile[i].walking_on) continue;
    if (!out.empty() && std::abs(out.back().to - profile[i].time) < 1e-9)
      out.back().to = end;
    else
      out.push_back({profile[i].time, end});
  }
  return out;
}

std::vector<Setpoint> drawProfile(const EpisodeRanges& r, PortableRandom& draw) {
  std::vector<Setpoint> profile;
  auto push = [&](double t, bool on, double v, double yaw) {
    t = onGrid(t, 100);
    if (!profile.empty() && !(t > profile.back().time + 1e-9)) return;
    profile.push_back({t, on, v, yaw});
  };
  auto drawReference = [&](double& v, double& yaw) {
    v = onGrid(draw.uniform(r.v_ref_min, r.v_ref_max), 1000);
    const double bound = std::floor(std::min(r.yaw_rate_max, v / r.min_turn_radius) * 1000.0) / 1000.0;
    yaw = draw.chance(0.2) ? 0.0 : onGrid(draw.uniform(-bound, bound), 1000);
  };
  double v = 0, yaw = 0;
  drawReference(v, yaw);
  if (r.held_reference) {
    push(0, true, v, yaw);
    return profile;
  }
  double t = 0;
  if (draw.chance(r.standing_start_probability)) {
    push(0, false, v, yaw);
    t = draw.uniform(1.0, 2.5);
  }
  push(t, true, v, yaw);
  t += draw.uniform(r.segment_min_s, r.segment_max_s);
  while (t < r.duration_s - 1.0) {
    if (draw.chance(r.stop_probability)) {
      push(t, false, v, yaw);
      t += draw.uniform(1, 3);
      push(t, true, v, yaw);
      t += draw.uniform(r.segment_min_s, r.segment_max_s);
      continue;
    }
    double next_v = 0, next_yaw = 0;
    drawReference(next_v, next_yaw);
    if (draw.chance(r.ramp_probability)) {
      // A ramp of 0.25 s steps; between two references inside the envelope every point of
      // the line is inside it too (|yaw| <= v / radius is a convex cone).
      const int n = 4 + draw.integer(9);  // 1-3 s
      for (int j = 1; j <= n; ++j) {
        const double f = double(j) / n;
        push(t + 0.25 * (j - 1), true, onGrid(v + f * (next_v - v), 1000), onGrid(yaw + f * (next_yaw - yaw), 1000));
      }
      t += 0.25 * n;
    } else {
      push(t, true, next_v, next_yaw);
    }
    v = next_v;
    yaw = next_yaw;
    t += draw.uniform(r.segment_min_s, r.segment_max_s);
  }
  return profile;
}

Disturbances drawDisturbances(const EpisodeRanges& r, const std::vector<Setpoint>& profile, PortableRandom& draw) {
  Disturbances d;
  if (draw.chance(r.pull_probability)) {
    std::vector<TimeWindow> walking;
    for (const TimeWindow& w : walkingIntervals(profile, r.duration_s))
      if (w.to - w.from > 2.0) walking.push_back(w);
    if (!walking.empty()) {
      const TimeWindow w = walking[std::size_t(draw.integer(int(walking.size())))];
      const double from = onGrid(draw.uniform(w.from + 0.5, w.to - 1.2), 100);
      const double to = onGrid(from + draw.uniform(0.2, 1.0), 100);
      const double heading = draw.uniform(-kPi, kPi);
      const double speed = draw.uniform(0.2 * r.pull_speed_max, r.pull_speed_max);
      d.pull = BodyPull{{from, to},
                        Eigen::Vector3d(onGrid(speed * std::cos(heading), 1000), onGrid(speed * std::sin(heading), 1000), 0)};
    }
  }
  if (draw.chance(r.block_stance_probability)) {
    const double from = onGrid(draw.uniform(2.0, r.duration_s - 3.0), 100);
    d.block_stance = LegWindow{kAllLegs[std::size_t(draw.integer(kLegCount))], {from, onGrid(from + draw.uniform(0.5, 2.0), 100)}};
  }
  if (draw.chance(r.geometry_change_probability)) {
    d.changed_leg = kAllLegs[std::size_t(draw.integer(kLegCount))];
    for (double& s : d.segment_scale) s = onGrid(draw.uniform(1 - r.geometry_change_max, 1 + r.geometry_change_max), 1000);
  }
  return d;
}

std::string robotYaml(const std::string& nominal_yaml, const RobotGeometry& nominal, const Disturbances& d) {
  if (!d.changed_leg) return nominal_yaml;
  YAML::Node root = YAML::Load(nominal_yaml);
  const LegGeometry& g = nominal.leg(*d.changed_leg);
  YAML::Node leg = root["legs"][std::string(name(*d.changed_leg))];
  const double lengths[3] = {g.coxa, g.femur, g.tibia};
  const char* keys[3] = {"coxa", "femur", "tibia"};
  for (int i = 0; i < 3; ++i) leg[keys[i]] = number(onGrid(lengths[i] * d.segment_scale[std::size_t(i)], 1e4));
  root["name"] = nominal.name + "_" + std::string(name(*d.changed_leg)) + "_changed";
  YAML::Emitter out;
  out << root;
  return std::string("# ") + "The robot of a robustness episode: " + std::string(name(*d.changed_leg)) +
         "'s segments changed (the controller is not told).\n" + out.c_str() + "\n";
}

// The next change of level of steps or ramps: up or down by 0.5-1 heights, the level kept
// within ±2 heights [m].
double levelChange(PortableRandom& draw, double level, double height) {
  const double rise = onGrid(draw.uniform(0.5, 1.0) * height, 1000);
  const bool may_rise = level + rise <= 2 * height + 1e-9, may_fall = level - rise >= -2 * height - 1e-9;
  return may_rise && (!may_fall || draw.chance(0.5)) ? rise : -rise;
}

// The terrain of a tiles, steps or ramps episode, as scenario lines under world:. Drawn from its
// own generator (seeded by the episode's seed), so that the rest of the episode is what
// the same index draws on any other ground.
std::string terrainYaml(GroundKind ground, double height, std::uint64_t seed) {
  constexpr double kFar = 16.0;                 // 30 s at 0.5 m/s stays within it [m]
  constexpr double kBehind = -0.5, kAhead = 0.7, kSide = 0.6;  // the flat start square [m]
  PortableRandom draw(seed);
  std::ostringstream y;
  if (ground == GroundKind::Tiles) {
    const double size = onGrid(draw.uniform(0.1, 0.3), 100);
    const std::uint64_t tile_seed = draw.bits() & 0x7fffffffu;
    const double regions[4][4] = {{-kFar, kFar, kSide, kFar},
                                  {-kFar, kFar, -kFar, -kSide},
                                  {kAhead, kFar, -kSide, kSide},
                                  {-kFar, kBehind, -kSide, kSide}};
    y << "  tiles:\n";
    for (int k = 0; k < 4; ++k)
      y << "    - {x: [" << number(regions[k][0]) << ", " << number(regions[k][1]) << "], y: [" << number(regions[k][2])
        << ", " << number(regions[k][3]) << "], size: " << number(size) << ", height: [0, " << number(height)
        << "], seed: " << tile_seed + std::uint64_t(k) << "}\n";
  } else if (ground == GroundKind::Steps) {
    // From the start square outwards each way: a step up or down every 0.8-1.5 m, the
    // level kept within ±2 heights; behind the body the levels are those of the steps
    // read backwards (a step at x sets the level from x on).
    auto levels = [&](double from, double direction) {
      std::vector<std::pair<double, double>> out;  // (x of the edge, level beyond it)
      double level = 0.0;
      for (double x = from; std::abs(x) < kFar; x += direction * onGrid(draw.uniform(0.8, 1.5), 100)) {
        level = onGrid(level + levelChange(draw, level, height), 1000);
        out.push_back({onGrid(x, 100), level});
      }
      return out;
    };
    const auto ahead = levels(kAhead, +1), behind = levels(kBehind, -1);
    y << "  steps:\n";
    // Behind, by increasing x: the step at an edge sets the level on its start side.
    for (std::size_t k = behind.size(); k-- > 0;)
      y << "    - {x: " << number(behind[k].first) << ", z: " << number(k > 0 ? behind[k - 1].second : 0.0) << "}\n";
    for (const auto& [x, level] : ahead) y << "    - {x: " << number(x) << ", z: " << number(level) << "}\n";
  } else if (ground == GroundKind::Ramps) {
    // Ahead of the start square only: a ramp lifts the floor beyond it too, so one behind
    // the body would lift the start.
    y << "  ramps:\n";
    double level = 0.0;
    for (double x = kAhead + onGrid(draw.uniform(0.0, 0.5), 100); x < kFar;) {
      const double run = onGrid(draw.uniform(0.8, 1.5), 100);
      const double rise = levelChange(draw, level, height);
      level = onGrid(level + rise, 1000);
      y << "    - {x: [" << number(x) << ", " << number(onGrid(x + run, 100)) << "], rise: " << number(rise) << "}\n";
      x = onGrid(x + run + draw.uniform(0.5, 1.0), 100);
    }
  } else if (ground == GroundKind::Slope) {
    // Two ramps, one along x and one along y, add up to the plane; a ramp rises by 1 m at
    // most (scenario files), so the plane reaches 1.8 m each way from the start, or less on
    // the steepest slopes, and the ground is level beyond.
    const double reach = std::min(1.8, 0.5 / height);
    const double gradient = draw.uniform(0.0, height), direction = draw.uniform(0.0, 2 * M_PI);
    const double rise_x = onGrid(gradient * std::cos(direction) * 2 * reach, 1000);
    const double rise_y = onGrid(gradient * std::sin(direction) * 2 * reach, 1000);
    y << "  ramps:\n    - {x: [" << number(-reach) << ", " << number(reach) << "], rise: " << number(rise_x) << "}\n"
      << "    - {y: [" << number(-reach) << ", " << number(reach) << "], rise: " << number(rise_y) << "}\n";
  }
  return y.str();
}

std::string scenarioYaml(const Episode& e, const StartPosture& start, std::uint64_t world_seed) {
  std::ostringstream y;
  y << "# A robustness episode (walknet_robustness, docs/robustness.md): replay it with\n"
    << "#   ./scripts/walk --scenario " << e.id << ".yaml\n";
  y << "name: " << e.id << "\n";
  y << "description: \"Robustness episode " << e.id << ": start " << toString(e.start_kind) << ", ground "
    << toString(e.ground) << "\"\n";
  y << "robot: " << e.robot_file_name << "\n";
  y << "run: {duration: " << number(e.duration_s) << "}\n";
  y << "world:\n  seed: " << world_seed << "\n";
  y << "  start:\n    height: " << number(start.height) << "\n    stance_width: " << number(start.stance_width)
    << "\n    foot_x: {";
  for (LegId leg : kAllLegs)
    y << (leg == LegId::L1 ? "" : ", ") << name(leg) << ": " << number(start.foot_x[index(leg)]);
  y << "}\n";
  if (e.ground == GroundKind::Compliant)
    y << "  compliant:\n    - {x: [-40, 40], y: [-40, 40], sink_rate: 0.02, max_sink: 0.02, drift: 0.01}\n";
  y << terrainYaml(e.ground, e.terrain_height, e.seed ^ 0x7e77a1ull);
  const Disturbances& d = e.disturbances;
  if (d.block_stance)
    y << "  block_stance:\n    - {leg: " << name(d.block_stance->leg) << ", from: " << number(d.block_stance->window.from)
      << ", to: " << number(d.block_stance->window.to) << "}\n";
  if (d.pull)
    y << "  pull:\n    - {from: " << number(d.pull->window.from) << ", to: " << number(d.pull->window.to)
      << ", velocity: [" << number(d.pull->velocity.x()) << ", " << number(d.pull->velocity.y()) << ", 0]}\n";
  y << "supervisor:\n  profile:\n";
  for (const Setpoint& s : e.profile)
    y << "    - {t: " << number(s.time) << ", walking_on: " << (s.walking_on ? "true" : "false")
      << ", v_ref: " << number(s.v_ref) << ", yaw_rate_ref: " << number(s.yaw_rate_ref) << "}\n";
  return y.str();
}

}  // namespace

std::string toString(StartKind kind) {
  switch (kind) {
    case StartKind::Uniform: return "uniform";
    case StartKind::SameStep: return "same_step";
    case StartKind::TripodLike: return "tripod_like";
    case StartKind::Workspace: return "workspace";
  }
  return "?";
}

std::string toString(GroundKind kind) {
  switch (kind) {
    case GroundKind::Flat: return "flat";
    case GroundKind::Compliant: return "compliant";
    case GroundKind::Tiles: return "tiles";
    case GroundKind::Steps: return "steps";
    case GroundKind::Ramps: return "ramps";
    case GroundKind::Slope: return "slope";
  }
  return "?";
}

Episode drawEpisode(const std::string& seed_set, int episode_index, const EpisodeRanges& ranges,
                    const ControllerParameters& controller, const RobotGeometry& nominal,
                    const std::string& nominal_robot_yaml) {
  PortableRandom draw = drawFor(seed_set, episode_index);
  Episode e;
  e.id = seed_set + "-" + std::to_string(episode_index);
  e.seed = draw.bits();
  e.duration_s = ranges.duration_s;
  if (ranges.ground)
    e.ground = *ranges.ground;
  else if (ranges.ground_mix == GroundMix::FlatOrCompliant)
    e.ground = draw.chance(ranges.compliant_probability) ? GroundKind::Compliant : GroundKind::Flat;
  else
    e.ground = draw.chance(0.5) ? GroundKind::Tiles : GroundKind::Steps;
  if (e.ground == GroundKind::Tiles || e.ground == GroundKind::Steps || e.ground == GroundKind::Ramps ||
      e.ground == GroundKind::Slope)
    e.terrain_height = ranges.terrain_height;
  e.profile = drawProfile(ranges, draw);
  if (ranges.held_reference) {
    e.held_reference = true;
    const double strokes_s = ranges.held_strokes * controller.step.step_length / e.profile.front().v_ref;
    e.duration_s = onGrid(std::min(std::max(ranges.duration_s, strokes_s), kMaxHeldDuration), 10);
  } else {
    e.disturbances = drawDisturbances(ranges, e.profile, draw);
  }
  e.robot_file_name = e.id + ".robot.yaml";
  e.robot_yaml = robotYaml(nominal_robot_yaml, nominal, e.disturbances);
  const RobotGeometry world_robot = parseRobotGeometry(e.robot_yaml, e.robot_file_name);

  const StepParameters& step = controller.step;
  for (int attempt = 0;; ++attempt) {
    e.start_kind = static_cast<StartKind>(draw.integer(4));
    e.start_step_position = drawStepPositions(e.start_kind, draw);
    StartPosture start;
    start.height = step.body_height;
    // Put down level on a slope, the body starts higher than it walks: at body_height its
    // uphill feet are out of reach on the steeper slopes.
    if (e.ground == GroundKind::Slope) start.height = onGrid(step.body_height + draw.uniform(0.0, 0.06), 1000);
    start.stance_width = e.start_kind == StartKind::Workspace
                             ? onGrid(step.stance_width + draw.uniform(-0.03, 0.03), 1e4)
                             : step.stance_width;
    for (LegId leg : kAllLegs) {
      const double aep = step.aep_x[std::size_t(segment(leg))];
      start.foot_x[index(leg)] = onGrid(aep - (1.0 - e.start_step_position[index(leg)]) * step.step_length, 1e4);
    }
    e.scenario_yaml = scenarioYaml(e, start, e.seed & 0x7fffffffu);
    try {
      const EpisodeSetup setup = parseEpisode(e);
      KinematicWorld world(setup.world_robot, setup.world);  // throws if it cannot stand so
      return e;
    } catch (const std::invalid_argument&) {
      if (attempt >= 100) throw std::runtime_error("episode " + e.id + ": no start posture the world can stand in");
    }
  }
}

EpisodeSetup parseEpisode(const Episode& episode) {
  const ConfigNode root = ConfigNode::parse(episode.scenario_yaml, episode.id + ".yaml");
  WorldConfig world = worldConfigFrom(root);
  return {world, setpointProfileFrom(root), parseRobotGeometry(episode.robot_yaml, episode.robot_file_name)};
}

std::string writeEpisode(const Episode& episode, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string scenario = (std::filesystem::path(dir) / (episode.id + ".yaml")).string();
  std::ofstream(scenario) << episode.scenario_yaml;
  std::ofstream((std::filesystem::path(dir) / episode.robot_file_name).string()) << episode.robot_yaml;
  return scenario;
}

}  // namespace walknet::robustness
