// The channel -> type contract. LCM's fingerprint ignores type names, so two structurally
// identical types would decode into each other (and lcm-spy would show the wrong name):
// every type must have its own fingerprint, and docs/channels.md must say exactly what the
// code publishes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <tuple>

#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/message_bus/topics.hpp"

namespace walknet {
namespace {

using AllTypes = std::tuple<supervisor_command_t, leg_sensor_t, leg_command_t, leg_coordination_t, body_state_t,
                            process_status_t, fault_t, emergency_stop_t, lifecycle_command_t>;

template <class A, class B>
bool decodesAs() {
  A a{};
  std::vector<unsigned char> buf(static_cast<std::size_t>(a.getEncodedSize()));
  a.encode(buf.data(), 0, static_cast<int>(buf.size()));
  B b{};
  return b.decode(buf.data(), 0, static_cast<int>(buf.size())) >= 0;
}

template <class A, class... Bs>
void expectOnlyItself(std::tuple<Bs...>*) {
  const auto check = [](bool decodes, bool same, const char* as) {
    EXPECT_EQ(decodes, same) << A::getTypeName() << " encoded, decoded as " << as;
  };
  (check(decodesAs<A, Bs>(), std::is_same_v<A, Bs>, Bs::getTypeName()), ...);
}

template <class... As>
void expectNoTypeDecodesAsAnother(std::tuple<As...>* all) {
  (expectOnlyItself<As>(all), ...);
}

TEST(ChannelTable, EveryTypeDecodesOnlyAsItself) { expectNoTypeDecodesAsAnother(static_cast<AllTypes*>(nullptr)); }

TEST(ChannelTable, EveryLcmFileIsATypeOfTheTable) {
  std::set<std::string> in_table;
  for (const auto& row : Channels().table()) in_table.insert(row.type_name);
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(WALKNET_SOURCE_DIR) + "/lcmtypes"))
    if (entry.path().extension() == ".lcm") files.insert("walknet." + entry.path().stem().string());
  EXPECT_EQ(files, in_table);
}

// Rows of the channel table in docs/channels.md: | `CHANNEL` | `walknet.type` | ...
std::map<std::string, std::string> documentedChannels() {
  std::ifstream in(std::string(WALKNET_SOURCE_DIR) + "/docs/channels.md");
  EXPECT_TRUE(in) << "docs/channels.md is missing";
  const std::regex row(R"(^\|\s*`([A-Za-z0-9_<>]+)`\s*\|\s*`(walknet\.[a-z_]+)`\s*\|)");
  std::map<std::string, std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    std::vector<std::string> names = {m[1]};
    auto expand = [&](const std::string& placeholder, const std::vector<std::string>& values) {
      std::vector<std::string> next;
      for (const auto& n : names) {
        const auto at = n.find(placeholder);
        if (at == std::string::npos) {
          next.push_back(n);
          continue;
        }
        for (const auto& v : values) next.push_back(std::string(n).replace(at, placeholder.size(), v));
      }
      names = next;
    };
    std::vector<std::string> legs;
    for (LegId leg : kAllLegs) legs.emplace_back(name(leg));
    expand("<leg>", legs);
    expand("<source>", standardProcessNames());
    for (const auto& n : names) out[n] = m[2];
  }
  return out;
}

TEST(ChannelTable, DocsListExactlyTheChannelsAndTypesOfTheCode) {
  const auto documented = documentedChannels();
  std::map<std::string, std::string> code;
  for (const auto& row : Channels().table()) code[row.channel] = row.type_name;
  for (const auto& [channel, type] : code) {
    auto it = documented.find(channel);
    if (it == documented.end()) {
      ADD_FAILURE() << channel << " (" << type << ") is not in docs/channels.md";
      continue;
    }
    EXPECT_EQ(it->second, type) << "docs/channels.md gives " << channel << " the wrong type";
  }
  for (const auto& [channel, type] : documented)
    EXPECT_TRUE(code.count(channel)) << "docs/channels.md lists " << channel << ", which the code does not have";
}

TEST(ChannelTable, PrefixIsPrependedAndValidated) {
  const Channels hex("HEX1_");
  EXPECT_EQ(hex.legSensor(LegId::R2).channel, "HEX1_LEG_SENSOR_R2");
  EXPECT_EQ(hex.status("leg_agent_L1").channel, "HEX1_STATUS_leg_agent_L1");
  EXPECT_THROW(Channels("bad prefix"), std::invalid_argument);
  EXPECT_THROW(Channels("A.*"), std::invalid_argument);
  EXPECT_THROW(Channels(std::string(50, 'X')), std::invalid_argument);
  EXPECT_NO_THROW(Channels(std::string(30, 'X')));
}

TEST(ChannelTable, AMessageOnTheWrongChannelIsCountedAndDropped) {
  LcmBus bus("memq://");
  const Channels channels;
  int sensors = 0;
  auto sub = bus.subscribe<leg_sensor_t>(channels.legSensor(LegId::L1), [&](const leg_sensor_t&) { ++sensors; });
  leg_command_t wrong{};
  bus.publish(Topic<leg_command_t>{channels.legSensor(LegId::L1).channel}, wrong);
  bus.handle(std::chrono::milliseconds(50));
  EXPECT_EQ(sensors, 0);
  EXPECT_EQ(bus.drops().on("LEG_SENSOR_L1"), 1u);
}

}  // namespace
}  // namespace walknet
