#pragma once
// Walking through hw_bridge in one process, on a fake clock (bridge_walk_odometry_test,
// mujoco_bridge_walk_test): a world behind WorldMotors on FakeCanNetworks plays the 18
// motors, hw_bridge's node drives them in its cycle (sample, sense, publish, the agents
// answer on memq://, actuate), and the six LegAgentNodes and the supervisor walk on the
// bridge's sensors; or, the direct path, the same agents straight on the world.

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bridge_rig.hpp"
#include "walknet/actuator/fake_can_bus.hpp"
#include "walknet/actuator/mit_motor_codec.hpp"
#include "walknet/body_supervisor/supervisor_node.hpp"
#include "walknet/hw_bridge/bridge_messages.hpp"
#include "walknet/kinematics/angles.hpp"
#include "walknet/leg_agent/leg_agent_node.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/sim_kinematic/can_motors.hpp"

namespace walknet::bridge_walk {

inline const std::string kConfig = std::string(WALKNET_SOURCE_DIR) + "/config/";
// The full-loop test's map (shipped map, slow-VM timeouts).
inline const std::string kLoopMap = std::string(WALKNET_SOURCE_DIR) + "/tests/hw_bridge/data/joint_map_loop.yaml";

inline RobotGeometry robot() { return loadRobotGeometry(kConfig + "robots/stick_insect.yaml"); }

struct WalkRecord {
  double true_distance = 0.0;      // world body x travelled [m]
  double odometry_distance = 0.0;  // bridge odometry x travelled [m]
  double true_mean_speed = 0.0;    // [m/s]
  double reported_mean_speed = 0.0;  // mean of the bridge's forward_speed [m/s]
  int undetermined = 0;            // bridge cycles whose pose was not determined
  int contact_mismatches = 0;      // leg-cycles where bridge contact != world contact
  int cycles = 0;
  bool fell = false;
  // Beyond x: the odometry's displacement and heading against the truth's at the end [m, rad],
  double true_y = 0.0, odometry_y = 0.0, true_yaw = 0.0, odometry_yaw = 0.0;
  // and the bridge's foot-load estimate against the world's load, over the leg-cycles [N].
  double load_error_rms = 0.0, load_error_mean = 0.0;
};

// How the legs are connected to the world.
enum class Path {
  Sampled,  // through hw_bridge's node: its cycle, the agents answering on the bus
  Direct,   // sensors and body from the world, commands straight into it (no bridge): the reference
};

struct Sample {
  std::array<LegSensorState, kLegCount> legs{};
  OdometryEstimate body;
};

// The world a walk runs on: its truth, what its motors turn, and its step straight from
// joint velocities (the direct path).
class WalkedWorld {
 public:
  virtual ~WalkedWorld() = default;
  virtual const World& world() const = 0;
  virtual MotorWorld& motors() = 0;
  virtual void stepDirect(const LegCommands& commands, double dt) = 0;
};

// The kinematic world on flat ground (the walks' default).
class KinematicWalkedWorld : public WalkedWorld {
 public:
  explicit KinematicWalkedWorld(const RobotGeometry& robot)
      : world_(robot, loadScenario(kConfig + "scenarios/flat.yaml")), motors_(world_) {}
  const World& world() const override { return world_; }
  MotorWorld& motors() override { return motors_; }
  void stepDirect(const LegCommands& commands, double dt) override { world_.step(commands, dt); }

 private:
  KinematicWorld world_;
  KinematicMotorWorld motors_;
};

// The chain of HwBridge.UmlFullLoop without processes: the world steps every `world_dt`,
// the bridge cycles every `bridge_every` world steps.
class BridgeWalk {
 public:
  // `world`: none, the kinematic world on flat ground; `map`: none, the full loop's.
  BridgeWalk(double world_dt, int bridge_every, Path path, std::unique_ptr<WalkedWorld> world = nullptr,
             std::optional<JointMap> map = std::nullopt)
      : world_dt_(world_dt), bridge_every_(bridge_every), path_(path), geometry_(robot()),
        walked_(world ? std::move(world) : std::make_unique<KinematicWalkedWorld>(geometry_)), world_(walked_->world()),
        map_(map ? std::move(*map) : loadJointMap(kLoopMap)), codec_(map_.host_id) {
    std::map<std::string, CanBus*> motor_side, host_side;
    for (const auto& name : map_.buses()) {
      networks_[name] = std::make_unique<FakeCanNetwork>(name);
      motor_side[name] = &networks_[name]->endpoint();
      host_side[name] = &networks_[name]->endpoint();
    }
    motors_ = std::make_unique<WorldMotors>(walked_->motors(), map_, codec_, motor_side);
    bridge_ = std::make_unique<HardwareBridge>(map_, geometry_, codec_, host_side);
    clock_.set(TimePoint{} + std::chrono::seconds(1000));
  }
  virtual ~BridgeWalk() = default;

  WalkRecord walk(double seconds) {
    WalkRecord r;
    const double x0 = world_.body().pose.translation.x(), y0 = world_.body().pose.translation.y();
    const double yaw0 = world_.body().roll_pitch_yaw.z();
    std::optional<double> odo_x0, odo_y0, odo_yaw0;
    double load_error_sum = 0.0, load_error_sq = 0.0;
    int load_samples = 0;
    double speed_sum = 0.0;
    const int steps = static_cast<int>(std::lround(seconds / world_dt_));
    for (int s = 0; s < steps; ++s) {
      clock_.advance(fromSeconds(world_dt_));
      if (s % bridge_every_ == 0) {
        Sample in;
        bool all = true;
        if (path_ == Path::Direct) {
          in = truth();
        } else {
          const CycleOutput out = bridgeCycle();  // the legs answered within it
          for (const auto& l : out.legs) all = all && l.measured;
          in.legs = out.legs;
          in.body = out.body;
        }
        if (all) {
          if (!odo_x0) {
            odo_x0 = in.body.pose.translation.x();
            odo_y0 = in.body.pose.translation.y();
            odo_yaw0 = in.body.pose.rollPitchYaw().z();
          }
          ++r.cycles;
          if (!in.body.determined) ++r.undetermined;
          for (LegId leg : kAllLegs) {
            const LegSensorState& sensed = in.legs[static_cast<std::size_t>(index(leg))];
            if (sensed.ground_contact != world_.leg(leg).ground_contact) ++r.contact_mismatches;
            const double error = sensed.load - world_.leg(leg).load;
            load_error_sum += error;
            load_error_sq += error * error;
            ++load_samples;
          }
          speed_sum += in.body.forward_speed;
          r.odometry_distance = in.body.pose.translation.x() - *odo_x0;
          r.odometry_y = in.body.pose.translation.y() - *odo_y0;
          r.odometry_yaw = wrapAngle(in.body.pose.rollPitchYaw().z() - *odo_yaw0);
          if (path_ == Path::Direct) legs(in);
        }
        if (path_ == Path::Sampled) motors_->serviceBuses();  // the commands
      }
      if (path_ == Path::Direct) {
        LegCommands c;
        for (LegId leg : kAllLegs) {
          auto& cmd = c[static_cast<std::size_t>(index(leg))];
          const LegVelocityCommand& v = direct_[static_cast<std::size_t>(index(leg))];
          cmd.velocity = JointAngles(v.velocity[0], v.velocity[1], v.velocity[2]);
          cmd.valid = true;
          cmd.stance = v.stance;
        }
        walked_->stepDirect(c, world_dt_);
      } else {
        motors_->step(world_dt_);
      }
      r.fell = r.fell || world_.body().fallen;
    }
    r.true_distance = world_.body().pose.translation.x() - x0;
    r.true_y = world_.body().pose.translation.y() - y0;
    r.true_yaw = wrapAngle(world_.body().roll_pitch_yaw.z() - yaw0);
    if (load_samples > 0) {
      r.load_error_mean = load_error_sum / load_samples;
      r.load_error_rms = std::sqrt(load_error_sq / load_samples);
    }
    r.true_mean_speed = r.true_distance / seconds;
    r.reported_mean_speed = r.cycles > 0 ? speed_sum / r.cycles : 0.0;
    return r;
  }

 protected:
  // Sets leg `leg`'s joint-velocity command (the direct path).
  void command(LegId leg, const LegVelocityCommand& c) { direct_[static_cast<std::size_t>(index(leg))] = c; }
  Sample truth() const {
    Sample s;
    for (LegId leg : kAllLegs) {
      LegSensorState& l = s.legs[static_cast<std::size_t>(index(leg))];
      const LegOutput& w = world_.leg(leg);
      l.angle = w.angles;
      l.velocity = w.velocity;
      l.load = w.load;
      l.ground_contact = w.ground_contact;
      l.measured = true;
    }
    const BodyOutput& b = world_.body();
    s.body.pose = b.pose;
    s.body.determined = true;
    s.body.forward_speed = b.forward_speed;
    s.body.yaw_rate = b.yaw_rate;
    s.body.height = b.height;
    s.body.feet_in_contact = b.legs_in_stance;
    s.body.stability_margin = b.stability_margin;
    s.body.supported = b.supported;
    return s;
  }
  // The direct path: the legs answer the world's state.
  virtual void legs(const Sample& in) = 0;
  // The bridged path: one cycle of hw_bridge's node, the legs answering within it.
  virtual CycleOutput bridgeCycle() = 0;
  std::int64_t utime() const { return std::chrono::duration_cast<std::chrono::microseconds>(clock_.now().time_since_epoch()).count(); }

  double world_dt_;
  int bridge_every_;
  Path path_;
  RobotGeometry geometry_;
  std::unique_ptr<WalkedWorld> walked_;
  const World& world_;
  JointMap map_;
  MitMotorCodec codec_;
  std::map<std::string, std::unique_ptr<FakeCanNetwork>> networks_;
  std::unique_ptr<WorldMotors> motors_;
  std::unique_ptr<HardwareBridge> bridge_;
  FakeClock clock_;
  std::array<LegVelocityCommand, kLegCount> direct_{};
};

// The real system: the supervisor and six LegAgentNodes on a memq:// bus, fed with the
// BODY_STATE and LEG_SENSOR_<leg> messages of hw_bridge's node (or, on the direct path, of
// the world's truth), their LEG_COMMAND_<leg> into the node (or the world).
class AgentBridgeWalk : public BridgeWalk {
 public:
  // `can_cycles_per_tick` > 1: the bridge's CAN cycle every `bridge_every` world steps, its
  // ticks that many CAN cycles apart (BridgeNodeOptions::can_rate_hz).
  // `world`, `map`: BridgeWalk's.
  AgentBridgeWalk(double world_dt, int bridge_every, double v_ref, Path path = Path::Sampled,
                  int can_cycles_per_tick = 1, std::unique_ptr<WalkedWorld> world = nullptr,
                  std::optional<JointMap> map = std::nullopt)
      : BridgeWalk(world_dt, bridge_every, path, std::move(world), std::move(map)), bus_("memq://"), channels_("BWALK_"),
        parameters_(loadControllerParameters(kConfig + "controller.yaml")),
        nets_(loadTargetNets(kConfig + "target_net.yaml")),
        supervisor_(bus_, clock_, channels_, SetpointProfile::constant(true, v_ref, 0.0), 20.0) {
    for (LegId leg : kAllLegs)
      agents_.push_back(std::make_unique<LegAgentNode>(
          bus_, clock_, channels_, LegController(geometry_.leg(leg), parameters_, nets_.for_leg[index(leg)]),
          parameters_.timing));
    if (path == Path::Direct) {
      for (LegId leg : kAllLegs)
        subscriptions_.push_back(bus_.subscribe<leg_command_t>(channels_.legCommand(leg), [this, leg](const leg_command_t& m) {
          std::string why;
          if (const auto c = legCommandFrom(m, leg, why)) command(leg, *c);
        }));
      return;
    }
    BridgeNodeOptions options;
    options.rate_hz = 1.0 / (world_dt * bridge_every * can_cycles_per_tick);
    if (can_cycles_per_tick > 1) options.can_rate_hz = 1.0 / (world_dt * bridge_every);
    options.auto_activate = true;
    options.insecure = true;  // memq:// in this process only
    options.rest_height = geometry_.body.rest_height;
    options.wall_utime = [this] { return utime(); };
    node_ = std::make_unique<BridgeNode>(bus_, clock_, *bridge_, channels_, options,
                                         inProcessWaits(
                                             bus_, clock_, [this] { return motors_->serviceBuses() > 0; },
                                             [this] { return pollNodes(); }));
    EXPECT_EQ(bridge_->state(), LifecycleState::Active);
  }

 protected:
  void legs(const Sample& in) override {
    const std::int64_t u = utime();
    bus_.publish(channels_.bodyState(), toMessage(in.body, tick_, u, geometry_.body.rest_height));
    for (LegId leg : kAllLegs)
      bus_.publish(channels_.legSensor(leg), toMessage(leg, in.legs[static_cast<std::size_t>(index(leg))], tick_, u));
    // Let every agent compute this tick (they wait for the neighbours' previous tick).
    for (int i = 0; i < 50; ++i) {
      bus_.handle(std::chrono::milliseconds(0));
      pollNodes();
      bool done = true;
      for (auto& a : agents_) done = done && a->lastTick() >= tick_;
      if (done) break;
    }
    bus_.handle(std::chrono::milliseconds(0));
    ++tick_;
  }
  CycleOutput bridgeCycle() override { return node_->cycle(); }
  // The supervisor and the agents compute what their inputs allow; true if an agent did.
  bool pollNodes() {
    supervisor_.poll();
    bool computed = false;
    for (auto& a : agents_) {
      const std::int64_t before = a->ticksComputed();
      a->poll();
      computed = computed || a->ticksComputed() != before;
    }
    return computed;
  }

 private:
  LcmBus bus_;
  Channels channels_;
  ControllerParameters parameters_;
  TargetNetSet nets_;
  SupervisorNode supervisor_;
  std::vector<std::unique_ptr<LegAgentNode>> agents_;
  std::vector<Subscription> subscriptions_;
  std::unique_ptr<BridgeNode> node_;
  std::int64_t tick_ = 0;
};

inline std::string describe(const WalkRecord& r) {
  std::ostringstream s;
  s << "truth " << r.true_distance << " m, odometry " << r.odometry_distance << " m, mean speed truth "
    << r.true_mean_speed << " reported " << r.reported_mean_speed << " m/s, undetermined " << r.undetermined << " of "
    << r.cycles << " cycles, contact mismatches " << r.contact_mismatches << ", y truth " << r.true_y << " odometry "
    << r.odometry_y << " m, yaw truth " << r.true_yaw << " odometry " << r.odometry_yaw << " rad, load error mean "
    << r.load_error_mean << " rms " << r.load_error_rms << " N" << (r.fell ? ", FELL" : "");
  return s.str();
}

}  // namespace walknet::bridge_walk
