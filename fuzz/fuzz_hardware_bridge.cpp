// The hardware bridge's CAN receive path and cycle on arbitrary traffic. The bridge runs
// the shipped joint map and robot on buses that deliver whatever the input says — any id,
// extended, RTR and error flags, a length byte beyond 8, replies of real motor ids with
// any payload — interleaved with leg commands (NaN included), cycles, lifecycle
// transitions and emergency stops. No kernel filter is in the way (the buses here pass
// every frame), so the bridge's own checks are what is tested:
//   - every received frame is counted exactly once: a reply, an unknown frame or an error frame;
//   - only a standard data frame on the host id, 6 or 8 long, from a motor of that bus is a reply;
//   - every frame sent is a standard 8-byte data frame to a motor of the map on its bus,
//     a command only to a leg that is commanded or holding, none while the e-stop is engaged;
//   - the sensors and the body estimate are finite.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <deque>
#include <memory>

#include "fuzz_check.hpp"
#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/hw_bridge/hardware_bridge.hpp"

namespace {

using namespace walknet;
using walknet::fuzz::Input;


// A bus that hands the bridge exactly what the input puts on it.
class FuzzBus final : public CanBus {
 public:
  explicit FuzzBus(std::string name) : name_(std::move(name)) {}
  const std::string& name() const override { return name_; }
  bool send(const CanFrame& frame) override {
    sent.push_back(frame);
    return !send_fails;
  }
  std::size_t receive(std::vector<CanFrame>& out) override {
    const std::size_t n = rx.size();
    out.insert(out.end(), rx.begin(), rx.end());
    rx.clear();
    return n;
  }
  bool waitReadable(std::chrono::milliseconds) override { return !rx.empty(); }
  void setFilters(const std::vector<CanFilter>&) override {}  // every frame reaches the bridge

  std::deque<CanFrame> rx;
  std::vector<CanFrame> sent;
  bool send_fails = false;

 private:
  std::string name_;
};

struct Fixture {
  JointMap map = loadJointMap(std::string(WALKNET_SOURCE_DIR) + "/config/hardware/joint_map.yaml");
  RobotGeometry robot = loadRobotGeometry(std::string(WALKNET_SOURCE_DIR) + "/config/robots/stick_insect.yaml");
  MitMotorCodec codec{map.host_id};
};

const JointConfig* motorOn(const JointMap& map, const std::string& bus, std::uint32_t id) {
  for (const JointConfig& c : map.joints)
    if (c.bus == bus && static_cast<std::uint32_t>(c.motor_id) == id) return &c;
  return nullptr;
}

void clearSent(std::vector<std::unique_ptr<FuzzBus>>& buses) {
  for (auto& b : buses) b->sent.clear();
}

// The frames sent since clearSent(): standard 8-byte frames to motors of the map on their
// bus; commands (if `commands` allows them at all) only to legs commanded or holding,
// none while the emergency stop is engaged.
void checkSent(std::vector<std::unique_ptr<FuzzBus>>& buses, const HardwareBridge& bridge, const JointMap& map,
               const MitMotorCodec& codec, bool commands) {
  for (const auto& b : buses) {
    for (const CanFrame& f : b->sent) {
      fuzz::check(!f.error && !f.extended && !f.rtr && f.length == 8, "a sent frame is a standard 8-byte frame");
      const JointConfig* c = motorOn(map, b->name(), f.id);
      fuzz::check(c != nullptr, "a frame sent to no motor of its bus: " + toString(f));
      if (codec.decodeSpecial(f)) continue;
      fuzz::check(commands, "a command frame from sense(): " + toString(f));
      fuzz::check(!bridge.emergencyStopEngaged(), "a command while the emergency stop is engaged");
      const LegMode mode = bridge.legMode(c->leg);
      fuzz::check(mode == LegMode::Commanded || mode == LegMode::Holding,
                  std::string("a command to a leg that is ") + toString(mode));
      fuzz::check(codec.decodeCommand(f, c->model.ranges).has_value(), "a sent command decodes");
    }
  }
  clearSent(buses);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Fixture fixture;
  const JointMap& map = fixture.map;
  const MitMotorCodec& codec = fixture.codec;
  Input in(data, size);

  std::vector<std::unique_ptr<FuzzBus>> buses;
  std::map<std::string, CanBus*> by_name;
  for (const auto& name : map.buses()) {
    buses.push_back(std::make_unique<FuzzBus>(name));
    by_name[name] = buses.back().get();
  }
  HardwareBridge bridge(map, fixture.robot, codec, by_name);
  TimePoint now{};
  bridge.transition(LifecycleTransition::Configure, now);
  if (!(in.byte() & 0x80)) bridge.transition(LifecycleTransition::Activate, now);

  std::uint64_t injected = 0, valid_replies = 0;
  for (int ops = 0; in.more() && ops < 2000; ++ops) {
    FuzzBus& bus = *buses[in.byte() % buses.size()];
    const std::uint8_t op = in.byte();
    switch (op % 8) {
      case 0:
      case 1: {  // any frame
        CanFrame f;
        const std::uint8_t flags = in.byte();
        f.extended = flags & 1;
        f.rtr = flags & 2;
        f.error = flags & 4;
        const std::uint32_t id = in.u32();
        f.id = (flags & 8) ? id : (flags & 16) ? map.host_id : (id & 0x7FF) % 24;
        f.error_class = in.u32();
        f.length = (flags & 32) ? in.byte() : static_cast<std::uint8_t>(in.byte() % 9);
        for (auto& b : f.data) b = in.byte();
        bus.rx.push_back(f);
        ++injected;
        const bool reply = !f.error && !f.extended && !f.rtr && f.id == map.host_id &&
                           (f.length == 6 || f.length == 8) && motorOn(map, bus.name(), f.data[0]);
        valid_replies += reply ? 1 : 0;
        break;
      }
      case 2: {  // a well-formed reply of a motor of this bus, any payload
        const JointConfig* c = nullptr;
        for (int tries = 0; !c && tries < 18; ++tries) {
          const JointConfig& j = map.joints[in.byte() % map.joints.size()];
          if (j.bus == bus.name()) c = &j;
        }
        if (!c) break;
        CanFrame f;
        f.id = map.host_id;
        f.length = (op & 8) ? 6 : 8;
        for (auto& b : f.data) b = in.byte();
        f.data[0] = static_cast<std::uint8_t>(c->motor_id);
        if (op & 16) f.data[7] = 0;   // mostly no error code,
        if (op & 32) f.data[6] = 30;  // and a cool motor, so that the cycle goes on
        bus.rx.push_back(f);
        ++injected;
        ++valid_replies;
        break;
      }
      case 3: {  // a leg command, any values
        LegVelocityCommand c;
        for (double& v : c.velocity) v = (op & 8) ? in.f64() : (static_cast<int>(in.byte()) - 128) / 32.0;
        c.tick = static_cast<std::int64_t>(in.u32());
        c.stance = op & 16;
        bridge.setLegCommand(legFromIndex(in.byte() % kLegCount), c, now);
        break;
      }
      case 4:
      case 5: {  // one cycle, some time later; what each of its calls sent is checked after it
        now += std::chrono::microseconds(static_cast<std::int64_t>(in.byte()) * 500);
        clearSent(buses);
        bridge.sample(now);
        checkSent(buses, bridge, map, codec, true);
        const CycleOutput out = bridge.sense(now);
        checkSent(buses, bridge, map, codec, false);  // sense() only leaves motor mode
        bridge.actuate(now);
        checkSent(buses, bridge, map, codec, true);
        for (const LegSensorState& s : out.legs) {
          fuzz::checkFinite(s.angle.sum() + s.velocity.sum() + s.torque.sum() + s.load, "a leg's sensors");
        }
        fuzz::checkFinite(out.body.pose.translation.sum() + out.body.pose.rotation.sum() + out.body.forward_speed +
                              out.body.yaw_rate + out.body.height,
                          "the body estimate");
        break;
      }
      case 6:
        bridge.transition(static_cast<LifecycleTransition>(in.byte() % 4), now);
        break;
      case 7:
        if (op & 8)
          bus.send_fails = !bus.send_fails;
        else
          bridge.emergencyStop(op & 16, "fuzz", now);
        break;
    }
  }
  bridge.readReplies(now);
  const BridgeCounters& n = bridge.counters();
  fuzz::check(n.replies + n.unknown_frames + n.error_frames == injected,
              "every frame counted once: " + std::to_string(n.replies) + " + " + std::to_string(n.unknown_frames) +
                  " + " + std::to_string(n.error_frames) + " != " + std::to_string(injected));
  fuzz::check(n.replies == valid_replies, "replies: " + std::to_string(n.replies) + " counted, " +
                                              std::to_string(valid_replies) + " valid");
  return 0;
}
