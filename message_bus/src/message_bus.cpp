#include "walknet/message_bus/message_bus.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <exception>
#include <optional>
#include <regex>

#include "walknet/message_bus/message_auth.hpp"

namespace walknet {

Subscription& Subscription::operator=(Subscription&& other) noexcept {
  if (this != &other) {
    reset();
    bus_ = std::exchange(other.bus_, nullptr);
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

void Subscription::reset() {
  if (bus_) bus_->unsubscribe(id_);
  bus_ = nullptr;
}

void DropCounter::drop(const std::string& channel, const std::string& why) {
  auto it = per_channel_.find(channel);
  if (it == per_channel_.end())
    it = per_channel_.emplace(per_channel_.size() < kMaxChannels ? channel : kOtherChannels, 0).first;
  const std::uint64_t n = ++it->second;
  ++total_;
  if (total_ <= 10) return spdlog::warn("dropped message #{} on channel {}: {}", n, it->first, why);
  ++unlogged_;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_log_ < std::chrono::seconds(1)) return;
  spdlog::warn("dropped {} more messages ({} in all); the last on channel {}: {}", unlogged_, total_, it->first, why);
  unlogged_ = 0;
  last_log_ = now;
}

std::uint64_t DropCounter::on(const std::string& channel) const {
  auto it = per_channel_.find(channel);
  return it == per_channel_.end() ? 0 : it->second;
}

struct MessageBus::Entry {
  std::string pattern;
  std::optional<std::regex> regex;  // none: the pattern is a channel name
  RawHandler handler;
  bool checked = false;
  bool removed = false;
  bool matches(const std::string& channel) const { return regex ? std::regex_match(channel, *regex) : pattern == channel; }
};

MessageBus::MessageBus() = default;
MessageBus::~MessageBus() = default;

SubscriptionId MessageBus::subscribeRaw(const std::string& channel, RawHandler handler) {
  return add(channel, std::move(handler), false);
}

SubscriptionId MessageBus::subscribeChecked(const std::string& channel, RawHandler handler) {
  return add(channel, std::move(handler), true);
}

SubscriptionId MessageBus::add(const std::string& channel, RawHandler handler, bool checked) {
  auto entry = std::make_unique<Entry>();
  entry->pattern = channel;
  if (channel.find_first_of(".[]()*+?{}|^$\\") != std::string::npos)
    entry->regex.emplace(channel, std::regex::ECMAScript | std::regex::optimize);
  entry->handler = std::move(handler);
  entry->checked = checked;
  const SubscriptionId id = next_id_++;
  entries_.emplace(id, std::move(entry));
  subscriptionsChanged();
  return id;
}

void MessageBus::unsubscribe(SubscriptionId id) {
  auto it = entries_.find(id);
  if (it == entries_.end()) return;
  if (dispatch_depth_ > 0) {
    it->second->removed = true;  // erased once the message being delivered is done
    return;
  }
  entries_.erase(it);
  subscriptionsChanged();
}

MessageBus::ChannelSet MessageBus::subscribedChannels() const {
  ChannelSet set;
  for (const auto& [id, e] : entries_) {
    if (e->removed) continue;
    if (e->regex) set.any = true;
    else set.names.push_back(e->pattern);
  }
  std::sort(set.names.begin(), set.names.end());
  set.names.erase(std::unique(set.names.begin(), set.names.end()), set.names.end());
  return set;
}

void MessageBus::setAuthenticator(std::unique_ptr<MessageAuthenticator> authenticator) {
  authenticator_ = std::move(authenticator);
}

void MessageBus::sign(const std::string& channel, std::vector<std::uint8_t>& message) {
  if (authenticator_) authenticator_->sign(channel, message);
}

bool MessageBus::deliver(const std::string& channel, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  bool matched = false;
  // The payload size once authenticated: verified once per message, however many
  // subscriptions see it (a second verification would call it a replay).
  std::optional<std::optional<std::size_t>> payload;
  ++dispatch_depth_;
  for (auto& [id, e] : entries_) {
    if (e->removed || !e->matches(channel)) continue;
    matched = true;
    std::size_t handed = size;
    if (e->checked) {
      if (!payload) {
        std::string why;
        payload = authenticator_ ? authenticator_->verify(channel, bytes, size, why)
                                 : std::optional<std::size_t>(sizeWithoutTrailer(bytes, size));
        if (!*payload) drops_.drop(channel, why);
      }
      if (!*payload) continue;
      handed = **payload;
    }
    try {
      e->handler(channel, data, handed);
    } catch (const std::exception& error) {
      drops_.drop(channel, std::string("its handler failed: ") + error.what());
    }
  }
  if (--dispatch_depth_ == 0) {
    bool erased = false;
    for (auto it = entries_.begin(); it != entries_.end();) {
      erased = erased || it->second->removed;
      it = it->second->removed ? entries_.erase(it) : std::next(it);
    }
    if (erased) subscriptionsChanged();
  }
  return matched;
}

}  // namespace walknet
