#include "walknet/message_bus/message_bus.hpp"

#include <spdlog/spdlog.h>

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
  const std::uint64_t n = ++per_channel_[channel];
  ++total_;
  if (n <= 10 || n % 1000 == 0)
    spdlog::warn("dropped message #{} on channel {}: {}", n, channel, why);
}

std::uint64_t DropCounter::on(const std::string& channel) const {
  auto it = per_channel_.find(channel);
  return it == per_channel_.end() ? 0 : it->second;
}

}  // namespace walknet
