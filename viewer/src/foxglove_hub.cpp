#include "walknet/viewer/foxglove_hub.hpp"

#include <nlohmann/json.hpp>

namespace walknet::viewer {
namespace {

// Status levels of the protocol.
constexpr int kStatusError = 2;

// A JSON number that is an integer in [0, 2^32): the protocol's ids.
std::optional<std::uint32_t> idOf(const nlohmann::json& v) {
  if (!v.is_number_unsigned()) return std::nullopt;
  const auto n = v.get<std::uint64_t>();
  if (n > 0xFFFFFFFFu) return std::nullopt;
  return static_cast<std::uint32_t>(n);
}

}  // namespace

FoxgloveHub::FoxgloveHub(const Clock& clock, double max_rate_hz, std::string server_name)
    : clock_(clock), server_name_(std::move(server_name)) {
  if (max_rate_hz > 0) min_interval_ = fromSeconds(1.0 / max_rate_hz);
}

std::string FoxgloveHub::advertisement(const std::vector<ChannelId>& ids) const {
  nlohmann::json channels = nlohmann::json::array();
  for (ChannelId id : ids) {
    const ChannelSpec& s = channels_.at(id).spec;
    channels.push_back({{"id", id},
                        {"topic", s.topic},
                        {"encoding", "json"},
                        {"schemaName", s.schema_name},
                        {"schema", s.schema},
                        {"schemaEncoding", "jsonschema"}});
  }
  return nlohmann::json{{"op", "advertise"}, {"channels", channels}}.dump();
}

ChannelId FoxgloveHub::addChannel(ChannelSpec spec) {
  const ChannelId id = next_channel_++;
  channels_[id].spec = std::move(spec);
  const std::string text = advertisement({id});
  for (auto& [cid, client] : clients_) client.link->sendText(text);
  return id;
}

ClientId FoxgloveHub::connect(std::unique_ptr<ClientLink> link) {
  const ClientId id = next_client_++;
  Client& client = clients_[id];
  client.link = std::move(link);
  client.link->sendText(nlohmann::json{{"op", "serverInfo"},
                                       {"name", server_name_},
                                       {"capabilities", nlohmann::json::array()},
                                       {"supportedEncodings", nlohmann::json::array()},
                                       {"metadata", nlohmann::json::object()},
                                       {"sessionId", std::to_string(id)}}
                            .dump());
  std::vector<ChannelId> ids;
  for (const auto& [cid, channel] : channels_) ids.push_back(cid);
  if (!ids.empty()) client.link->sendText(advertisement(ids));
  return id;
}

void FoxgloveHub::disconnect(ClientId id) {
  auto it = clients_.find(id);
  if (it == clients_.end()) return;
  for (const auto& [sub, channel] : it->second.subscriptions) --channels_.at(channel).subscribers;
  clients_.erase(it);
}

void FoxgloveHub::reject(Client& client, const std::string& why) {
  ++counts_.rejected_client_messages;
  if (client.link->buffered() > kMaxBufferedBytes) return;  // a flooding client floods only itself, and not far
  client.link->sendText(nlohmann::json{{"op", "status"}, {"level", kStatusError}, {"message", why}}.dump());
}

void FoxgloveHub::receiveBinary(ClientId id, std::size_t size) {
  auto it = clients_.find(id);
  if (it == clients_.end()) return;
  reject(it->second, "binary message of " + std::to_string(size) + " bytes ignored: this server takes no client data");
}

void FoxgloveHub::receiveText(ClientId id, const std::string& text) {
  auto it = clients_.find(id);
  if (it == clients_.end()) return;
  Client& client = it->second;
  const nlohmann::json msg = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (msg.is_discarded() || !msg.is_object()) return reject(client, "not a JSON object");
  const auto op = msg.find("op");
  if (op == msg.end() || !op->is_string()) return reject(client, "no op");
  if (*op == "subscribe") {
    const auto subs = msg.find("subscriptions");
    if (subs == msg.end() || !subs->is_array()) return reject(client, "subscribe without subscriptions");
    for (const auto& s : *subs) {
      if (!s.is_object() || !s.contains("id") || !s.contains("channelId")) {
        reject(client, "a subscription needs id and channelId");
        continue;
      }
      const auto sub = idOf(s["id"]);
      const auto channel = idOf(s["channelId"]);
      if (!sub || !channel) {
        reject(client, "subscription ids are integers in [0, 2^32)");
        continue;
      }
      subscribe(client, *sub, *channel);
    }
    return;
  }
  if (*op == "unsubscribe") {
    const auto ids = msg.find("subscriptionIds");
    if (ids == msg.end() || !ids->is_array()) return reject(client, "unsubscribe without subscriptionIds");
    for (const auto& s : *ids) {
      const auto sub = idOf(s);
      if (!sub) {
        reject(client, "subscription ids are integers in [0, 2^32)");
        continue;
      }
      unsubscribe(client, *sub);
    }
    return;
  }
  reject(client, "op not supported: " + op->get<std::string>().substr(0, 64));
}

void FoxgloveHub::subscribe(Client& client, std::uint32_t subscription, ChannelId channel_id) {
  auto channel = channels_.find(channel_id);
  if (channel == channels_.end())
    return reject(client, "no channel " + std::to_string(channel_id));
  if (client.subscriptions.count(subscription))
    return reject(client, "subscription id " + std::to_string(subscription) + " in use");
  if (client.subscriptions.size() >= kMaxSubscriptionsPerClient) return reject(client, "too many subscriptions");
  client.subscriptions[subscription] = channel_id;
  ++channel->second.subscribers;
  if (channel->second.spec.latched && channel->second.last_message)
    sendMessage(client, subscription, channel->second.last_time_ns, *channel->second.last_message);
}

void FoxgloveHub::unsubscribe(Client& client, std::uint32_t subscription) {
  auto it = client.subscriptions.find(subscription);
  if (it == client.subscriptions.end()) return reject(client, "no subscription " + std::to_string(subscription));
  --channels_.at(it->second).subscribers;
  client.subscriptions.erase(it);
}

bool FoxgloveHub::wanted(ChannelId id) const {
  auto it = channels_.find(id);
  if (it == channels_.end()) return false;
  const Channel& c = it->second;
  if (c.subscribers == 0 && !c.spec.latched) return false;
  return !c.last_sent || clock_.now() - *c.last_sent >= min_interval_;
}

void FoxgloveHub::sendMessage(Client& client, std::uint32_t subscription, std::uint64_t log_time_ns,
                              const std::string& json) {
  if (client.link->buffered() > kMaxBufferedBytes) {
    ++counts_.skipped_for_slow_clients;
    return;
  }
  // Message data: opcode 0x01, subscription id (uint32), receive time [ns] (uint64), the
  // payload; little-endian.
  std::vector<std::uint8_t> frame(1 + 4 + 8 + json.size());
  frame[0] = 0x01;
  for (int i = 0; i < 4; ++i) frame[1 + i] = static_cast<std::uint8_t>(subscription >> (8 * i));
  for (int i = 0; i < 8; ++i) frame[5 + i] = static_cast<std::uint8_t>(log_time_ns >> (8 * i));
  std::copy(json.begin(), json.end(), frame.begin() + 13);
  client.link->sendBinary(frame);
  ++counts_.messages_sent;
}

void FoxgloveHub::publish(ChannelId id, std::uint64_t log_time_ns, const std::string& json) {
  auto it = channels_.find(id);
  if (it == channels_.end()) return;
  Channel& c = it->second;
  c.last_sent = clock_.now();
  c.last_time_ns = log_time_ns;
  if (c.spec.latched) c.last_message = json;
  if (c.subscribers == 0) return;
  for (auto& [cid, client] : clients_)
    for (const auto& [sub, channel] : client.subscriptions)
      if (channel == id) sendMessage(client, sub, log_time_ns, json);
}

}  // namespace walknet::viewer
