#include "walknet/message_bus/topics.hpp"

#include <stdexcept>

namespace walknet {
namespace {

// The longest channel the table makes, less the prefix ("STATUS_body_supervisor").
constexpr std::size_t kLcmChannelMax = 63;

template <class Msg>
ChannelInfo row(const Topic<Msg>& topic) {
  // Every type is in LCM package walknet; lcm-spy shows the qualified name.
  return {topic.channel, std::string("walknet.") + Msg::getTypeName(), Msg::getHash()};
}

}  // namespace

Channels::Channels(std::string prefix) : prefix_(std::move(prefix)) {
  for (char c : prefix_) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok)
      throw std::invalid_argument("channel prefix '" + prefix_ +
                                  "' may hold only letters, digits and '_' (it is part of a regular expression)");
  }
  for (const auto& info : table())
    if (info.channel.size() > kLcmChannelMax)
      throw std::invalid_argument("channel prefix '" + prefix_ + "' makes channel " + info.channel + " " +
                                  std::to_string(info.channel.size()) +
                                  " characters long; LCM allows 63, use a shorter prefix");
}

std::vector<std::string> standardProcessNames() {
  std::vector<std::string> names = {"sim_kinematic", "hw_bridge", "body_supervisor"};
  for (LegId leg : kAllLegs) names.push_back("leg_agent_" + std::string(name(leg)));
  return names;
}

std::vector<ChannelInfo> Channels::table() const {
  std::vector<ChannelInfo> rows;
  rows.push_back(row(supervisorCommand()));
  rows.push_back(row(bodyState()));
  rows.push_back(row(simGroundTruth()));
  for (LegId leg : kAllLegs) rows.push_back(row(legSensor(leg)));
  for (LegId leg : kAllLegs) rows.push_back(row(legCommand(leg)));
  for (LegId leg : kAllLegs) rows.push_back(row(legCoordination(leg)));
  for (const auto& source : standardProcessNames()) rows.push_back(row(status(source)));
  rows.push_back(row(fault()));
  rows.push_back(row(emergencyStop()));
  rows.push_back(row(lifecycleCommand()));
  return rows;
}

}  // namespace walknet
