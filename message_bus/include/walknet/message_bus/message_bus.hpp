#pragma once
// The message bus every process is wired to: publish/subscribe of raw byte buffers by
// channel, and a typed layer on top for the lcm-gen message types. Components take a
// MessageBus& and never see LCM; the one LCM implementation is LcmBus (lcm_bus.hpp).

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <map>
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
  // Counts one dropped message and logs it (every drop up to 10 per channel, then every 1000th).
  void drop(const std::string& channel, const std::string& why);
  std::uint64_t total() const { return total_; }
  std::uint64_t on(const std::string& channel) const;

 private:
  std::map<std::string, std::uint64_t> per_channel_;
  std::uint64_t total_ = 0;
};

class MessageBus {
 public:
  virtual ~MessageBus() = default;

  virtual void publishRaw(const std::string& channel, const void* data, std::size_t size) = 0;
  // `channel` is a channel name or a regular expression anchored at both ends.
  virtual SubscriptionId subscribeRaw(const std::string& channel, RawHandler handler) = 0;
  virtual void unsubscribe(SubscriptionId id) = 0;
  // Dispatches the messages that are waiting, waiting at most `timeout` for the first one.
  // Returns the number of messages dispatched.
  virtual int handle(std::chrono::milliseconds timeout) = 0;

  template <class Msg>
  void publish(const Topic<Msg>& topic, const Msg& msg) {
    const int size = msg.getEncodedSize();
    buffer_.resize(static_cast<std::size_t>(size));
    msg.encode(buffer_.data(), 0, size);
    publishRaw(topic.channel, buffer_.data(), buffer_.size());
  }

  // The handler sees only messages that pass decodeChecked as Msg (wire_check.hpp); the
  // others are counted in drops(). An exception out of the handler is counted as a drop
  // too: no received byte ends a process.
  template <class Msg>
  [[nodiscard]] Subscription subscribe(const Topic<Msg>& topic, std::function<void(const Msg&)> handler) {
    auto id = subscribeRaw(topic.channel, [this, handler = std::move(handler)](
                                              const std::string& channel, const void* data, std::size_t size) {
      Msg msg;
      std::string why;
      if (!decodeChecked(data, size, msg, why)) return drops_.drop(channel, why);
      try {
        handler(msg);
      } catch (const std::exception& e) {
        drops_.drop(channel, std::string("its handler failed: ") + e.what());
      }
    });
    return Subscription(this, id);
  }

  DropCounter& drops() { return drops_; }
  const DropCounter& drops() const { return drops_; }

 private:
  std::vector<std::uint8_t> buffer_;
  DropCounter drops_;
};

}  // namespace walknet
