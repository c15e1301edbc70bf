#pragma once
// Every channel of the system and its message type, in one place. A Topic<Msg> carries
// its type, so publishing or subscribing a channel with the wrong type does not compile.
// docs/channels.md documents this table; tests/message_bus/channel_table_test.cpp checks
// that the two agree.

#include <cstdint>
#include <string>
#include <vector>

#include "walknet/body_state_t.hpp"
#include "walknet/emergency_stop_t.hpp"
#include "walknet/fault_t.hpp"
#include "walknet/leg_command_t.hpp"
#include "walknet/leg_coordination_t.hpp"
#include "walknet/leg_sensor_t.hpp"
#include "walknet/legs.hpp"
#include "walknet/lifecycle_command_t.hpp"
#include "walknet/process_status_t.hpp"
#include "walknet/supervisor_command_t.hpp"

namespace walknet {

template <class Msg>
struct Topic {
  std::string channel;
};

// One row of the channel table: what lcm-spy and the docs show.
struct ChannelInfo {
  std::string channel;
  std::string type_name;
  std::int64_t fingerprint;
};

// Channel names for one robot. The prefix (a robot name such as "HEX1_") lets several
// robots or tests share one network without crosstalk.
class Channels {
 public:
  // Throws std::invalid_argument if the prefix has characters other than A-Z a-z 0-9 _
  // or makes a channel name longer than LCM's 63 characters.
  explicit Channels(std::string prefix = "");

  const std::string& prefix() const { return prefix_; }

  Topic<supervisor_command_t> supervisorCommand() const { return {prefix_ + "SUPERVISOR_COMMAND"}; }
  Topic<body_state_t> bodyState() const { return {prefix_ + "BODY_STATE"}; }
  // The simulator's true body state while it plays the robot's motors on CAN
  // (sim_kinematic --io can): BODY_STATE is then the bridge's odometry estimate.
  Topic<body_state_t> simGroundTruth() const { return {prefix_ + "SIM_GROUND_TRUTH"}; }
  Topic<leg_sensor_t> legSensor(LegId leg) const { return {prefix_ + "LEG_SENSOR_" + std::string(name(leg))}; }
  Topic<leg_command_t> legCommand(LegId leg) const { return {prefix_ + "LEG_COMMAND_" + std::string(name(leg))}; }
  Topic<leg_coordination_t> legCoordination(LegId leg) const {
    return {prefix_ + "LEG_COORD_" + std::string(name(leg))};
  }
  // `source` is a process name such as leg_agent_L1, sim_kinematic, hw_bridge.
  Topic<process_status_t> status(const std::string& source) const { return {prefix_ + "STATUS_" + source}; }
  // A regular expression matching every process's status channel.
  Topic<process_status_t> anyStatus() const { return {prefix_ + "STATUS_.*"}; }
  Topic<fault_t> fault() const { return {prefix_ + "FAULT"}; }
  Topic<emergency_stop_t> emergencyStop() const { return {prefix_ + "EMERGENCY_STOP"}; }
  Topic<lifecycle_command_t> lifecycleCommand() const { return {prefix_ + "LIFECYCLE_COMMAND"}; }

  // Every concrete channel with its type; status channels are listed for the standard
  // process names.
  std::vector<ChannelInfo> table() const;

 private:
  std::string prefix_;
};

// The process names that publish status, as used in STATUS_<source>.
std::vector<std::string> standardProcessNames();

}  // namespace walknet
