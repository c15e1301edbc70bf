#pragma once
// The Foxglove WebSocket protocol (subprotocol "foxglove.websocket.v1", JSON encoding) on
// the server's side, without a socket: channels advertised with their JSON Schemas,
// clients that subscribe and unsubscribe, messages sent to the subscribers of their
// channel. The page of walknet_view is such a client, and so are Foxglove and Lichtblick.
//
// What a client sends is hostile: text that is not JSON, an unknown op, a subscription of
// a channel that does not exist or an id used twice is counted, answered with a status
// message of level error, and otherwise ignored; binary messages (client publishing,
// which this server does not offer) likewise. Nothing a client sends reaches the robot.
//
// The viewer only reads: a channel sends at most max_rate_hz messages a second (the rest
// are never encoded), and a client whose socket has more than kMaxBufferedBytes waiting
// misses messages instead of making the server wait or grow without bound.

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "walknet/clock.hpp"
#include "walknet/viewer/channel_sink.hpp"

namespace walknet::viewer {

inline constexpr const char* kFoxgloveSubprotocol = "foxglove.websocket.v1";

// One client's connection, as the transport gives it.
class ClientLink {
 public:
  virtual ~ClientLink() = default;
  virtual void sendText(const std::string& text) = 0;
  virtual void sendBinary(const std::vector<std::uint8_t>& bytes) = 0;
  // Bytes queued on the connection and not yet written.
  virtual std::size_t buffered() const = 0;
};

using ClientId = std::uint64_t;

struct HubCounts {
  std::uint64_t messages_sent = 0;          // message frames written to clients
  std::uint64_t rejected_client_messages = 0;  // malformed or not understood
  std::uint64_t skipped_for_slow_clients = 0;  // frames a client missed with its socket full
};

class FoxgloveHub final : public ChannelSink {
 public:
  static constexpr std::size_t kMaxBufferedBytes = 8u << 20;
  static constexpr std::size_t kMaxSubscriptionsPerClient = 4096;

  // max_rate_hz <= 0: no limit.
  FoxgloveHub(const Clock& clock, double max_rate_hz, std::string server_name);

  // Advertises it to the clients connected now; later ones get it on connecting.
  ChannelId addChannel(ChannelSpec spec) override;

  ClientId connect(std::unique_ptr<ClientLink> link);
  void disconnect(ClientId client);
  void receiveText(ClientId client, const std::string& text);
  void receiveBinary(ClientId client, std::size_t size);

  // True when some client subscribes to it (or it is latched) and its rate allows one now.
  bool wanted(ChannelId channel) const override;
  // Sends `json` to every subscriber (log_time_ns: the message's time, for the client's
  // timeline) and keeps it, if latched, as the channel's last message.
  void publish(ChannelId channel, std::uint64_t log_time_ns, const std::string& json) override;

  const HubCounts& counts() const { return counts_; }
  std::size_t clientCount() const { return clients_.size(); }

 private:
  struct Channel {
    ChannelSpec spec;
    std::optional<TimePoint> last_sent;
    std::uint64_t last_time_ns = 0;
    std::optional<std::string> last_message;
    std::size_t subscribers = 0;
  };
  struct Client {
    std::unique_ptr<ClientLink> link;
    std::map<std::uint32_t, ChannelId> subscriptions;  // subscription id -> channel
  };
  void reject(Client& client, const std::string& why);
  void subscribe(Client& client, std::uint32_t subscription, ChannelId channel);
  void unsubscribe(Client& client, std::uint32_t subscription);
  void sendMessage(Client& client, std::uint32_t subscription, std::uint64_t log_time_ns, const std::string& json);
  std::string advertisement(const std::vector<ChannelId>& ids) const;

  const Clock& clock_;
  Duration min_interval_{0};
  std::string server_name_;
  std::map<ChannelId, Channel> channels_;
  ChannelId next_channel_ = 1;
  std::map<ClientId, Client> clients_;
  ClientId next_client_ = 1;
  HubCounts counts_;
};

}  // namespace walknet::viewer
