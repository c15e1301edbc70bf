// The only file of walknet that includes LCM.
#include "walknet/message_bus/lcm_bus.hpp"

#include <lcm/lcm-cpp.hpp>

#include <cerrno>
#include <map>
#include <stdexcept>

namespace walknet {
namespace {
// LCM's default of 30 queued messages per subscription is too small for a lockstep world
// that publishes a burst of 14 messages per tick to a slow reader.
constexpr int kQueueCapacity = 1000;
}  // namespace

struct LcmBus::Impl {
  explicit Impl(const std::string& url) : lcm(url) {}
  lcm::LCM lcm;
  std::map<SubscriptionId, std::pair<lcm::Subscription*, RawHandler>> subscriptions;
  SubscriptionId next_id = 1;
};

LcmBus::LcmBus(const std::string& url) : impl_(std::make_unique<Impl>(url)), url_(url) {
  if (!impl_->lcm.good())
    throw std::runtime_error("cannot open LCM URL '" + (url.empty() ? std::string("(LCM default)") : url) +
                             "': check its spelling (e.g. udpm://239.255.76.67:7667?ttl=0 or memq://) and, "
                             "for udpm, that a multicast route exists (ip route add 224.0.0.0/4 dev lo)");
}

LcmBus::~LcmBus() {
  for (auto& [id, entry] : impl_->subscriptions) impl_->lcm.unsubscribe(entry.first);
}

void LcmBus::publishRaw(const std::string& channel, const void* data, std::size_t size) {
  if (impl_->lcm.publish(channel, data, static_cast<unsigned int>(size)) != 0)
    drops().drop(channel, "publish failed (message too large or network down)");
}

SubscriptionId LcmBus::subscribeRaw(const std::string& channel, RawHandler handler) {
  const SubscriptionId id = impl_->next_id++;
  auto& entry = impl_->subscriptions[id];
  entry.second = std::move(handler);
  RawHandler* target = &entry.second;  // std::map nodes do not move
  entry.first = impl_->lcm.subscribeFunction<RawHandler*>(
      channel,
      [](const lcm::ReceiveBuffer* rbuf, const std::string& ch, RawHandler* h) {
        (*h)(ch, rbuf->data, rbuf->data_size);
      },
      target);
  entry.first->setQueueCapacity(kQueueCapacity);
  return id;
}

void LcmBus::unsubscribe(SubscriptionId id) {
  auto it = impl_->subscriptions.find(id);
  if (it == impl_->subscriptions.end()) return;
  impl_->lcm.unsubscribe(it->second.first);
  impl_->subscriptions.erase(it);
}

int LcmBus::handle(std::chrono::milliseconds timeout) {
  int handled = 0;
  int rc = impl_->lcm.handleTimeout(static_cast<int>(timeout.count()));
  while (rc > 0) {
    ++handled;
    rc = impl_->lcm.handleTimeout(0);
  }
  // A signal (SIGINT/SIGTERM asking the program to stop) interrupts LCM's select(): not
  // an error, the caller's loop sees stopRequested() next.
  if (rc < 0 && errno == EINTR) return handled;
  if (rc < 0) throw std::runtime_error("LCM handle failed on " + url_);
  return handled;
}

}  // namespace walknet
