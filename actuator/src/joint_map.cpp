#include "walknet/actuator/joint_map.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "walknet/config_file.hpp"

namespace walknet {
namespace {

// A gear ratio outside these makes the gains through the gear (kp / ratio^2) overflow or
// vanish (0 / 0 is NaN): no hexapod joint has one.
constexpr double kMinGearRatio = 0.01, kMaxGearRatio = 1000.0;

constexpr std::initializer_list<const char*> kJointFields = {
    "bus", "motor_id", "model", "direction", "zero_offset", "gear_ratio", "limits", "max_velocity", "kp", "kd"};

ValueRange range(const ConfigNode& node) {
  const auto v = node.numbers<2>();
  if (!(v[0] < v[1])) node.fail("expected [min, max] with min < max");
  if (!validRange({v[0], v[1]})) {
    std::ostringstream msg;
    msg << "expected [min, max] within +-" << kMaxRangeMagnitude << " and at least " << kMinRangeSpan
        << " wide, found [" << v[0] << ", " << v[1] << "]";
    node.fail(msg.str());
  }
  return {v[0], v[1]};
}

MotorModel motorModel(const std::string& name, const ConfigNode& node) {
  node.allowOnly({"position", "velocity", "kp", "kd", "torque", "temperature_offset", "reply_torque_scale"});
  MotorModel m;
  m.name = name;
  m.ranges.position = range(node["position"]);
  m.ranges.velocity = range(node["velocity"]);
  m.ranges.kp = range(node["kp"]);
  m.ranges.kd = range(node["kd"]);
  m.ranges.torque = range(node["torque"]);
  if (m.ranges.kp.min < 0 || m.ranges.kd.min < 0) node.fail("kp and kd ranges must not go below 0");
  m.ranges.temperature_offset = node.numberOr("temperature_offset", 0.0);
  m.reply_torque_scale = node.has("reply_torque_scale") ? node["reply_torque_scale"].positive() : 1.0;
  return m;
}

// A joint field from the joint, else from joint_defaults, else reported missing on the joint.
ConfigNode pick(const ConfigNode& joint, const std::optional<ConfigNode>& defaults, const std::string& key) {
  if (joint.has(key)) return joint[key];
  if (defaults && defaults->has(key)) return (*defaults)[key];
  return joint[key];
}

std::string text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

FaultPolicy faultPolicy(const ConfigNode& node) {
  const std::string t = node.text();
  if (t == "leg") return FaultPolicy::Leg;
  if (t == "robot") return FaultPolicy::Robot;
  node.fail("expected 'leg' (a fault makes its leg safe) or 'robot' (a fault makes the whole robot safe), found '" +
            t + "'");
}

BridgeSettings bridgeSettings(const ConfigNode& node) {
  node.allowOnly({"command_timeout_s", "passive_timeout_s", "hold_kd", "reply_timeout_s", "max_temperature_c",
                  "contact_load_n", "max_tracking_error", "compliant_stance", "gravity_feed_forward", "fault_policy",
                  "bus_bitrate_bps"});
  BridgeSettings s;
  if (node.has("command_timeout_s")) s.command_timeout = node["command_timeout_s"].positive();
  if (node.has("passive_timeout_s")) s.passive_timeout = node["passive_timeout_s"].positive();
  if (node.has("hold_kd")) s.hold_kd = node["hold_kd"].positive();
  if (node.has("reply_timeout_s")) s.reply_timeout = node["reply_timeout_s"].positive();
  if (node.has("max_temperature_c")) s.max_temperature = node["max_temperature_c"].number();
  if (node.has("contact_load_n")) s.contact_load = node["contact_load_n"].number();
  if (node.has("max_tracking_error")) s.max_tracking_error = node["max_tracking_error"].positive();
  if (node.has("compliant_stance")) s.compliant_stance = node["compliant_stance"].boolean();
  if (node.has("gravity_feed_forward")) s.gravity_feed_forward = node["gravity_feed_forward"].boolean();
  if (node.has("fault_policy")) s.fault_policy = faultPolicy(node["fault_policy"]);
  if (node.has("bus_bitrate_bps")) s.bus_bitrate = node["bus_bitrate_bps"].positive();
  if (s.passive_timeout <= s.command_timeout)
    node["passive_timeout_s"].fail("must be longer than command_timeout_s (" + text(s.command_timeout) +
                                   "): a stale leg first holds, then goes passive");
  return s;
}

}  // namespace

const char* jointName(int joint) {
  static constexpr const char* kNames[] = {"alpha", "beta", "gamma"};
  return joint >= 0 && joint < kJointsPerLeg ? kNames[joint] : "?";
}

std::string JointConfig::label() const {
  return std::string(name(leg)) + "." + jointName(joint) + " (" + bus + " id " + std::to_string(motor_id) + ")";
}

std::vector<std::string> JointMap::buses() const {
  std::vector<std::string> out;
  for (const auto& j : joints)
    if (std::find(out.begin(), out.end(), j.bus) == out.end()) out.push_back(j.bus);
  return out;
}

JointMap jointMapFrom(const ConfigNode& root) {
  root.allowOnly({"protocol", "host_id", "motor_models", "bridge", "joint_defaults", "joints"});
  JointMap map;
  if (root.has("protocol") && root["protocol"].text() != "mit")
    root["protocol"].fail("only 'mit' (the MIT Mini-Cheetah protocol) is implemented, found '" +
                          root["protocol"].text() + "'");
  if (root.has("host_id")) {
    const int host = root["host_id"].integer();
    if (host < 0 || host > 0x7FF) root["host_id"].fail("expected an 11-bit CAN id 0..2047, found " + std::to_string(host));
    map.host_id = static_cast<std::uint32_t>(host);
  }
  std::map<std::string, MotorModel> models;
  const ConfigNode models_node = root["motor_models"];
  for (const auto& key : models_node.keys()) models[key] = motorModel(key, models_node[key]);
  if (root.has("bridge")) map.settings = bridgeSettings(root["bridge"]);
  const auto defaults = root.optional("joint_defaults");
  if (defaults) {
    defaults->allowOnly(kJointFields);
    if (defaults->has("motor_id")) (*defaults)["motor_id"].fail("a motor id is per joint, it has no default");
  }

  const ConfigNode joints = root["joints"];
  joints.allowOnly({"L1", "L2", "L3", "R1", "R2", "R3"});
  std::map<std::pair<std::string, int>, std::string> used;  // (bus, id) -> field of the joint using it
  for (LegId leg : kAllLegs) {
    const ConfigNode leg_node = joints[std::string(name(leg))];
    leg_node.allowOnly({"alpha", "beta", "gamma"});
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const ConfigNode node = leg_node[jointName(j)];
      node.allowOnly(kJointFields);
      JointConfig& c = map.joints[static_cast<std::size_t>(index(leg) * kJointsPerLeg + j)];
      c.leg = leg;
      c.joint = j;
      c.bus = pick(node, defaults, "bus").text();
      const ConfigNode id_node = node["motor_id"];
      c.motor_id = id_node.integer();
      if (c.motor_id < 1 || c.motor_id > 0x7FF) id_node.fail("expected a CAN id 1..2047, found " + std::to_string(c.motor_id));
      if (static_cast<std::uint32_t>(c.motor_id) == map.host_id)
        id_node.fail("motor id " + std::to_string(c.motor_id) + " is the host id the motors reply on; pick another");
      auto [it, fresh] = used.emplace(std::make_pair(c.bus, c.motor_id), node.field());
      if (!fresh)
        id_node.fail("motor id " + std::to_string(c.motor_id) + " on " + c.bus + " is already used by " + it->second);
      const ConfigNode model_node = pick(node, defaults, "model");
      const auto model = models.find(model_node.text());
      if (model == models.end()) {
        std::string known;
        for (const auto& [k, v] : models) known += (known.empty() ? "" : ", ") + k;
        model_node.fail("unknown motor model '" + model_node.text() + "' (motor_models has: " + known + ")");
      }
      c.model = model->second;
      const ConfigNode dir = pick(node, defaults, "direction");
      c.direction = dir.number();
      if (c.direction != 1.0 && c.direction != -1.0) dir.fail("expected 1 or -1, found " + text(c.direction));
      c.zero_offset = pick(node, defaults, "zero_offset").number();
      c.gear_ratio = pick(node, defaults, "gear_ratio").numberIn(kMinGearRatio, kMaxGearRatio);
      const ConfigNode lim = pick(node, defaults, "limits");
      const ValueRange l = range(lim);
      c.limits = {l.min, l.max};
      // The motor's 16-bit position field must cover the whole joint range, else the
      // bridge could command a position the protocol cannot express.
      const ValueRange& pr = c.model.ranges.position;
      for (double q : {c.limits.lo, c.limits.hi}) {
        const double p = c.motorPosition(q);
        if (p < pr.min || p > pr.max)
          lim.fail("joint angle " + text(q) + " rad is motor position " + text(p) + " rad, outside the " + c.model.name +
                   " position range [" + text(pr.min) + ", " + text(pr.max) + "]; check zero_offset, gear_ratio and limits");
      }
      const ConfigNode vel = pick(node, defaults, "max_velocity");
      c.max_velocity = vel.positive();
      if (c.motorVelocity(c.max_velocity) > c.model.ranges.velocity.max * (1 + 1e-12))
        vel.fail("is " + text(c.gear_ratio * c.max_velocity) + " rad/s at the motor, beyond the " + c.model.name +
                 " velocity range " + text(c.model.ranges.velocity.max));
      const ConfigNode kp = pick(node, defaults, "kp");
      c.kp = kp.number();
      if (c.kp < 0 || c.motorGain(c.kp) > c.model.ranges.kp.max)
        kp.fail("expected 0.." + text(c.model.ranges.kp.max * c.gear_ratio * c.gear_ratio) + " N m/rad (the " +
                c.model.name + " kp range through the gear), found " + text(c.kp));
      const ConfigNode kd = pick(node, defaults, "kd");
      c.kd = kd.number();
      if (c.kd < 0 || c.motorGain(c.kd) > c.model.ranges.kd.max)
        kd.fail("expected 0.." + text(c.model.ranges.kd.max * c.gear_ratio * c.gear_ratio) + " N m s/rad (the " +
                c.model.name + " kd range through the gear), found " + text(c.kd));
      if (c.motorGain(map.settings.hold_kd) > c.model.ranges.kd.max) {
        const bool given = root.has("bridge") && root["bridge"].has("hold_kd");
        (given ? root["bridge"]["hold_kd"] : root).fail("bridge.hold_kd " + text(map.settings.hold_kd) +
                                                         " is beyond the kd range of " + c.label());
      }
    }
  }
  return map;
}

JointMap loadJointMap(const std::string& file) { return jointMapFrom(ConfigNode::loadFile(file)); }
JointMap parseJointMap(const std::string& yaml_text, const std::string& origin) {
  return jointMapFrom(ConfigNode::parse(yaml_text, origin));
}

CanBus* busOf(const JointConfig& joint, const std::map<std::string, CanBus*>& buses) {
  auto it = buses.find(joint.bus);
  if (it == buses.end() || it->second == nullptr)
    throw std::invalid_argument("the joint map puts " + joint.label() + " on CAN interface " + joint.bus +
                                ", but no bus was opened for it");
  return it->second;
}

}  // namespace walknet
