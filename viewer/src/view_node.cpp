#include "walknet/viewer/view_node.hpp"

#include "walknet/analysis/message_conversion.hpp"
#include "walknet/viewer/json_message.hpp"
#include "walknet/viewer/scene.hpp"

namespace walknet::viewer {

std::string frameTopic(const std::string& prefix) { return "walknet_view/" + prefix + "frame"; }
std::string sceneTopic(const std::string& prefix) { return "walknet_view/" + prefix + "scene"; }

struct ViewNode::Robot {
  Robot(const std::string& prefix, const RobotGeometry& geometry) : channels(prefix), view(prefix, geometry) {}
  Channels channels;
  RobotView view;
  ChannelId frame = 0, scene = 0;
  std::int64_t last_body_tick = 0;
  std::vector<Subscription> subscriptions;
};

template <class Msg>
void ViewNode::forward(Robot& robot, const Topic<Msg>& topic, std::function<bool(const Msg&)> use) {
  const Schema& schema = schemaOf<Msg>();
  const ChannelId id = hub_.addChannel({topic.channel, schemaName(schema), jsonSchemaOf(schema).dump(), false});
  robot.subscriptions.push_back(bus_.subscribe<Msg>(topic, [this, id, use, &schema](const Msg& msg) {
    if (use && !use(msg)) return;
    ++messages_seen_;
    if (!hub_.wanted(id)) return;
    const std::vector<std::uint8_t> payload = encodePayload(msg);
    hub_.publish(id, wall_clock_(), payloadToJson(schema, payload.data(), payload.size()).dump());
  }));
}

ViewNode::ViewNode(MessageBus& bus, ChannelSink& hub, const RobotGeometry& geometry,
                   const std::vector<std::string>& prefixes, const std::optional<TerrainView>& terrain,
                   WallClockNs wall_clock)
    : bus_(bus), hub_(hub), geometry_(geometry), wall_clock_(std::move(wall_clock)) {
  if (terrain) {
    const ChannelId t = hub_.addChannel({kTerrainTopic, "walknet.terrain", terrainJsonSchema().dump(), true});
    const ChannelId s =
        hub_.addChannel({kTerrainSceneTopic, "foxglove.SceneUpdate", sceneUpdateJsonSchema().dump(), true});
    hub_.publish(t, wall_clock_(), toJson(*terrain).dump());
    hub_.publish(s, wall_clock_(), sceneUpdate(*terrain).dump());
  }
  for (const std::string& prefix : prefixes) {
    robots_.push_back(std::make_unique<Robot>(prefix, geometry_));
    Robot& r = *robots_.back();
    const Channels& c = r.channels;
    r.frame = hub_.addChannel({frameTopic(prefix), "walknet.view_frame", frameJsonSchema().dump(), false});
    r.scene = hub_.addChannel({sceneTopic(prefix), "foxglove.SceneUpdate", sceneUpdateJsonSchema().dump(), false});
    forward<supervisor_command_t>(r, c.supervisorCommand(), [&r](const supervisor_command_t& m) {
      r.view.onSupervisor(analysis::toSupervisorSample(m, r.last_body_tick));
      return true;
    });
    forward<body_state_t>(r, c.bodyState(), [&r](const body_state_t& m) {
      r.last_body_tick = m.tick;
      r.view.onBody(analysis::toBodySample(m));
      return true;
    });
    forward<body_state_t>(r, c.simGroundTruth(), {});
    for (LegId leg : kAllLegs) {
      const std::string sensor_channel = c.legSensor(leg).channel;
      forward<leg_sensor_t>(r, c.legSensor(leg), [this, &r, leg, sensor_channel](const leg_sensor_t& m) {
        if (m.leg != index(leg)) {
          bus_.drops().drop(sensor_channel, "leg field names another leg");
          return false;
        }
        r.view.onSensor(leg, analysis::toLegSensorSample(m));
        return true;
      });
      const std::string command_channel = c.legCommand(leg).channel;
      forward<leg_command_t>(r, c.legCommand(leg), [this, &r, leg, command_channel](const leg_command_t& m) {
        const auto sample = analysis::toLegCommandSample(m);
        if (m.leg != index(leg) || !sample) {
          bus_.drops().drop(command_channel, "leg or state out of range");
          return false;
        }
        r.view.onCommand(leg, *sample);
        return true;
      });
      forward<leg_coordination_t>(r, c.legCoordination(leg), {});
    }
    for (const std::string& source : standardProcessNames()) forward<process_status_t>(r, c.status(source), {});
    forward<fault_t>(r, c.fault(), {});
    forward<emergency_stop_t>(r, c.emergencyStop(), {});
    forward<lifecycle_command_t>(r, c.lifecycleCommand(), {});
  }
}

ViewNode::~ViewNode() = default;

void ViewNode::flush() {
  for (auto& r : robots_) {
    if (!r->view.hasNewFrame()) continue;
    const bool frame = hub_.wanted(r->frame), scene = hub_.wanted(r->scene);
    if (!frame && !scene) continue;
    const ViewFrame f = r->view.frame();
    const std::uint64_t now = wall_clock_();
    if (frame) hub_.publish(r->frame, now, toJson(f, geometry_).dump());
    if (scene) hub_.publish(r->scene, now, sceneUpdate(f, geometry_, now).dump());
  }
}

}  // namespace walknet::viewer
