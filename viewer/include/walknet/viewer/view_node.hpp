#pragma once
// The view's message converter: every channel of each robot prefix, through the bus's
// checked and authenticated subscriptions (MessageBus::subscribe: a datagram that is not a
// well-formed, genuine walknet message never reaches this code), into the robots' views
// and to a sink (the Foxglove hub, an MCAP file) as JSON; and each robot's frame and scene
// whenever the sink wants one.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "walknet/kinematics/geometry.hpp"
#include "walknet/message_bus/message_bus.hpp"
#include "walknet/viewer/channel_sink.hpp"
#include "walknet/viewer/robot_view.hpp"
#include "walknet/viewer/terrain_view.hpp"

namespace walknet::viewer {

// Nanoseconds since the Unix epoch: the time of the messages sent on (the wall clock live,
// the log's time when converting a log).
using WallClockNs = std::function<std::uint64_t()>;

// The view's own channels (the robot's keep their LCM names).
std::string frameTopic(const std::string& prefix);
std::string sceneTopic(const std::string& prefix);
inline constexpr const char* kTerrainTopic = "walknet_view/terrain";
inline constexpr const char* kTerrainSceneTopic = "walknet_view/terrain_scene";

class ViewNode {
 public:
  // Throws std::invalid_argument for a prefix Channels refuses.
  ViewNode(MessageBus& bus, ChannelSink& sink, const RobotGeometry& geometry, const std::vector<std::string>& prefixes,
           const std::optional<TerrainView>& terrain, WallClockNs wall_clock);
  ~ViewNode();
  ViewNode(const ViewNode&) = delete;
  ViewNode& operator=(const ViewNode&) = delete;

  // Publishes the frames and scenes that changed and are due.
  void flush();

  // The robot messages seen on the robot's channels (after the bus's checks).
  std::uint64_t messagesSeen() const { return messages_seen_; }

 private:
  struct Robot;
  // Sends the channel's messages on to the hub; `use`, if given, sees each first and
  // returns false for one it drops (counted by the bus), which then goes no further.
  template <class Msg>
  void forward(Robot& robot, const Topic<Msg>& topic, std::function<bool(const Msg&)> use);

  MessageBus& bus_;
  ChannelSink& hub_;
  RobotGeometry geometry_;
  WallClockNs wall_clock_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::uint64_t messages_seen_ = 0;
};

}  // namespace walknet::viewer
