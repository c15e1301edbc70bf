#include "walknet/scenario/scenario.hpp"

#include <cmath>
#include <filesystem>

#include "walknet/config_dir.hpp"
#include "walknet/config_file.hpp"

namespace walknet {
namespace {

std::array<double, 2> range(const ConfigNode& node) {
  const auto v = node.numbers<2>();
  if (!(v[0] < v[1])) node.fail("expected [low, high] with low < high");
  return v;
}

// A range in x or y inside the world.
std::array<double, 2> extent(const ConfigNode& node) {
  const auto v = range(node);
  if (v[0] < -kWorldExtent || v[1] > kWorldExtent)
    node.fail("expected a range within the world, [-" + std::to_string(int(kWorldExtent)) + ", " +
              std::to_string(int(kWorldExtent)) + "] m");
  return v;
}

std::uint64_t seedOf(const ConfigNode& node) {
  const int seed = node.integer();
  if (seed < 0) node.fail("expected a whole number >= 0");
  return static_cast<std::uint64_t>(seed);
}

std::vector<GroundStep> groundSteps(const ConfigNode& list) {
  std::vector<GroundStep> out;
  for (const auto& item : list.elements()) {
    item.allowOnly({"x", "z"});
    const GroundStep step{item["x"].numberIn(-kWorldExtent, kWorldExtent), item["z"].numberIn(-1, 1)};
    if (!out.empty() && !(step.x > out.back().x))
      item["x"].fail("expected more than the previous step's x (" + std::to_string(out.back().x) + " m)");
    out.push_back(step);
  }
  return out;
}

Ramp ramp(const ConfigNode& item) {
  item.allowOnly({"x", "y", "rise"});
  if (item.has("x") == item.has("y")) item.fail("expected either x: [from, to] or y: [from, to], not both");
  Ramp r;
  r.along_y = item.has("y");
  const auto span = extent(item[r.along_y ? "y" : "x"]);
  r.from = span[0];
  r.to = span[1];
  r.rise = item["rise"].numberIn(-1, 1);
  if (std::abs(r.rise) > kMaxRampSlope * (r.to - r.from))
    item["rise"].fail("steeper than 45 degrees over its " + std::to_string(r.to - r.from) + " m: the world has no slipping");
  return r;
}

TileField tileField(const ConfigNode& item) {
  item.allowOnly({"x", "y", "size", "height", "seed"});
  const auto x = extent(item["x"]), y = extent(item["y"]);
  TileField field{x[0], x[1], y[0], y[1], item["size"].numberIn(0.01, 100), 0.0, 0.0, 1};
  const auto height = range(item["height"]);
  if (height[0] < -1 || height[1] > 1) item["height"].fail("expected tops within [-1, 1] m");
  field.height_lo = height[0];
  field.height_hi = height[1];
  const double tiles = std::ceil((x[1] - x[0]) / field.size) * std::ceil((y[1] - y[0]) / field.size);
  if (tiles > kMaxTilesPerField)
    item["size"].fail("makes " + std::to_string(tiles) + " tiles in this region, more than " +
                      std::to_string(int(kMaxTilesPerField)));
  if (item.has("seed")) field.seed = seedOf(item["seed"]);
  return field;
}

TimeWindow timeWindow(const ConfigNode& item) {
  TimeWindow w{item["from"].number(), item["to"].number()};
  if (!(w.from < w.to)) item["to"].fail("expected 'to' later than 'from' (" + std::to_string(w.from) + " s)");
  return w;
}

LegId legOf(const ConfigNode& node) {
  const auto leg = parseLeg(node.text());
  if (!leg) node.fail("expected a leg name L1, L2, L3, R1, R2 or R3, found '" + node.text() + "'");
  return *leg;
}

std::vector<LegWindow> legWindows(const ConfigNode& list) {
  std::vector<LegWindow> out;
  for (const auto& item : list.elements()) {
    item.allowOnly({"leg", "from", "to"});
    out.push_back({legOf(item["leg"]), timeWindow(item)});
  }
  return out;
}

StartPosture startPosture(const ConfigNode& node) {
  node.allowOnly({"height", "stance_width", "foot_x"});
  StartPosture start;
  if (node.has("height")) start.height = node["height"].positive();
  if (node.has("stance_width")) start.stance_width = node["stance_width"].positive();
  if (const auto foot_x = node.optional("foot_x")) {
    foot_x->allowOnly({"L1", "L2", "L3", "R1", "R2", "R3"});
    for (LegId leg : kAllLegs)
      start.foot_x[index(leg)] = foot_x->numberOr(std::string(name(leg)), start.foot_x[index(leg)]);
  }
  return start;
}

void readWorld(const ConfigNode& world, WorldConfig& config) {
  world.allowOnly({"dt", "seed", "max_joint_speed", "lift_off_height", "leg_compliance", "start", "blocks",
                   "steps", "ramps", "tiles", "compliant", "clamp_foot", "block_stance", "pull"});
  if (world.has("dt")) config.dt = world["dt"].numberIn(1e-4, 0.1);
  if (world.has("seed")) config.seed = seedOf(world["seed"]);
  if (world.has("max_joint_speed")) config.max_joint_speed = world["max_joint_speed"].positive();
  if (world.has("lift_off_height")) config.lift_off_height = world["lift_off_height"].positive();
  if (world.has("leg_compliance")) config.leg_compliance = world["leg_compliance"].numberIn(0, 0.1);
  if (const auto start = world.optional("start")) config.start = startPosture(*start);
  if (const auto blocks = world.optional("blocks")) {
    for (const auto& item : blocks->elements()) {
      item.allowOnly({"x", "y", "height"});
      const auto x = range(item["x"]);
      const auto y = item.has("y") ? range(item["y"]) : std::array<double, 2>{-kWorldExtent, kWorldExtent};
      config.blocks.push_back({x[0], x[1], y[0], y[1], item["height"].positive()});
    }
  }
  if (const auto steps = world.optional("steps")) config.steps = groundSteps(*steps);
  if (const auto ramps = world.optional("ramps"))
    for (const auto& item : ramps->elements()) config.ramps.push_back(ramp(item));
  if (const auto tiles = world.optional("tiles"))
    for (const auto& item : tiles->elements()) config.tiles.push_back(tileField(item));
  if (const auto patches = world.optional("compliant")) {
    for (const auto& item : patches->elements()) {
      item.allowOnly({"x", "y", "sink_rate", "max_sink", "drift"});
      const auto x = range(item["x"]), y = range(item["y"]);
      CompliantPatch patch{x[0], x[1], y[0], y[1], 0.0, 0.0, 0.0};
      patch.sink_rate = item.has("sink_rate") ? item["sink_rate"].numberIn(0, 10) : 0.0;
      patch.max_sink = item.has("max_sink") ? item["max_sink"].numberIn(0, 1) : 0.0;
      patch.drift = item.has("drift") ? item["drift"].numberIn(0, 10) : 0.0;
      config.compliant.push_back(patch);
    }
  }
  if (const auto list = world.optional("clamp_foot")) config.clamp_foot = legWindows(*list);
  if (const auto list = world.optional("block_stance")) config.block_stance = legWindows(*list);
  if (const auto pulls = world.optional("pull")) {
    for (const auto& item : pulls->elements()) {
      item.allowOnly({"from", "to", "velocity"});
      const auto v = item["velocity"].numbers<3>();
      config.pull.push_back({timeWindow(item), Eigen::Vector3d(v[0], v[1], v[2])});
    }
  }
}

}  // namespace

WorldConfig worldConfigFrom(const ConfigNode& root) {
  root.allowOnly({"name", "description", "robot", "world", "supervisor", "controller", "run", "expect"});
  WorldConfig config;
  config.name = root.textOr("name", std::filesystem::path(root.file()).stem().string());
  config.description = root.textOr("description", "");
  if (root.has("robot")) {
    std::filesystem::path robot = root["robot"].text();
    if (robot.is_relative()) robot = std::filesystem::path(root.file()).parent_path() / robot;
    config.robot_file = robot.lexically_normal().string();
  }
  if (const auto world = root.optional("world")) readWorld(*world, config);
  return config;
}

WorldConfig loadScenario(const std::string& file) { return worldConfigFrom(ConfigNode::loadFile(file)); }

WorldConfig parseScenario(const std::string& yaml_text, const std::string& origin) {
  return worldConfigFrom(ConfigNode::parse(yaml_text, origin));
}

std::string defaultRobotFile() { return configFile("robots/stick_insect.yaml"); }

}  // namespace walknet
