#pragma once
// The message bus every process is wired to: publish/subscribe of raw byte buffers by
// channel, and a typed layer on top for the lcm-gen message types that checks every
// received byte (wire_check.hpp) and, with a key, who sent it (message_auth.hpp).
// Subscriptions and their dispatch live here; a transport only moves bytes. Components
// take a MessageBus& and never see LCM; the one transport is LcmBus (lcm_bus.hpp).

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "walknet/message_bus/topics.hpp"
#include "walknet/message_bus/wire_check.hpp"

namespace walknet {

using RawHandler = std::function<void(const std::string& channel, const void* data, std::size_t size)>;
using SubscriptionId = std::uint64_t;

class MessageBus;

// Unsubscribes when destroyed, so a component that dies before the bus leaves no handler
// that points into it.
class Subscription {
 public:
  Subscription() = default;
  Subscription(MessageBus* bus, SubscriptionId id) : bus_(bus), id_(id) {}
  Subscription(Subscription&& other) noexcept { *this = std::move(other); }
  Subscription& operator=(Subscription&& other) noexcept;
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;
  ~Subscription() { reset(); }
  void reset();

 private:
  MessageBus* bus_ = nullptr;
  SubscriptionId id_ = 0;
};

// Messages that arrived but could not be used: counted per channel, never thrown.
class DropCounter {
 public:
  // Counts one dropped message and logs it: the first 10, then at most one line a second
  // with the count since the last one and the last reason (a flood does not flood the log).
  void drop(const std::string& channel, const std::string& why);
  std::uint64_t total() const { return total_; }
  std::uint64_t on(const std::string& channel) const;

  // Channels beyond this many are counted together under kOtherChannels: a sender of
  // made-up channel names cannot grow the table.
  static constexpr std::size_t kMaxChannels = 256;
  static constexpr const char* kOtherChannels = "(other channels)";

 private:
  std::map<std::string, std::uint64_t> per_channel_;
  std::uint64_t total_ = 0;
  std::uint64_t unlogged_ = 0;
  std::chrono::steady_clock::time_point last_log_{};
};

class MessageAuthenticator;

class MessageBus {
 public:
  MessageBus();
  virtual ~MessageBus();

  // Sends `data` on `channel` as it is (no signature: publish() signs).
  virtual void publishRaw(const std::string& channel, const void* data, std::size_t size) = 0;
  // Dispatches the messages that are waiting, waiting at most `timeout` for the first one.
  // Returns the number of messages dispatched to at least one subscription. Microseconds,
  // so a loop at 1 kHz can wait for its next tick without rounding it up to a millisecond
  // (a transport that cannot wait that finely rounds up).
  virtual int handle(std::chrono::microseconds timeout) = 0;

  // Every message on `channel` (a channel name or a regular expression anchored at both
  // ends) as it arrived: unchecked, with its authentication trailer. For recorders.
  SubscriptionId subscribeRaw(const std::string& channel, RawHandler handler);
  void unsubscribe(SubscriptionId id);

  // With an authenticator, publish() signs every message and subscribe() delivers only
  // messages it verifies (message_auth.hpp); without, neither.
  void setAuthenticator(std::unique_ptr<MessageAuthenticator> authenticator);
  const MessageAuthenticator* authenticator() const { return authenticator_.get(); }

  template <class Msg>
  void publish(const Topic<Msg>& topic, const Msg& msg) {
    const int size = msg.getEncodedSize();
    buffer_.resize(static_cast<std::size_t>(size));
    msg.encode(buffer_.data(), 0, size);
    sign(topic.channel, buffer_);
    publishRaw(topic.channel, buffer_.data(), buffer_.size());
  }

  // The handler sees only messages that are authentic (when the bus has a key) and pass
  // decodeChecked as Msg (wire_check.hpp); the others are counted in drops().
  template <class Msg>
  [[nodiscard]] Subscription subscribe(const Topic<Msg>& topic, std::function<void(const Msg&)> handler) {
    auto id = subscribeChecked(topic.channel, [this, handler = std::move(handler)](
                                                  const std::string& channel, const void* data, std::size_t size) {
      Msg msg;
      std::string why;
      if (!decodeChecked(data, size, msg, why)) return drops_.drop(channel, why);
      handler(msg);
    });
    return Subscription(this, id);
  }

  DropCounter& drops() { return drops_; }
  const DropCounter& drops() const { return drops_; }

 protected:
  // The channels some subscription reads: exact names, and whether a pattern subscription
  // (e.g. ".*") reads any channel. A transport may tell its network which to deliver.
  struct ChannelSet {
    std::vector<std::string> names;
    bool any = false;
  };
  ChannelSet subscribedChannels() const;
  // Called whenever subscribedChannels() may have changed.
  virtual void subscriptionsChanged() {}
  // Transports call this once per received message. Returns true if a subscription matched.
  // An exception out of a handler is counted as a drop: no received byte ends a process.
  bool deliver(const std::string& channel, const void* data, std::size_t size);

 private:
  struct Entry;
  // Like subscribeRaw, but the handler gets the payload only, after authentication.
  SubscriptionId subscribeChecked(const std::string& channel, RawHandler handler);
  SubscriptionId add(const std::string& channel, RawHandler handler, bool checked);
  void sign(const std::string& channel, std::vector<std::uint8_t>& message);

  std::vector<std::uint8_t> buffer_;
  DropCounter drops_;
  std::unique_ptr<MessageAuthenticator> authenticator_;
  std::map<SubscriptionId, std::unique_ptr<Entry>> entries_;
  SubscriptionId next_id_ = 1;
  int dispatch_depth_ = 0;
};

}  // namespace walknet
