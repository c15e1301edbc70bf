#include "walknet/actuator/fake_can_bus.hpp"

#include <algorithm>

namespace walknet {

bool FakeCanEndpoint::send(const CanFrame& frame) { return network_.transmit(this, frame); }

std::size_t FakeCanEndpoint::receive(std::vector<CanFrame>& out) {
  const std::size_t n = rx_.size();
  out.insert(out.end(), rx_.begin(), rx_.end());
  rx_.clear();
  return n;
}

void FakeCanEndpoint::deliver(const CanFrame& frame) {
  if (!frame.error && filtered_) {
    const bool pass = std::any_of(filters_.begin(), filters_.end(), [&](const CanFilter& f) {
      return (frame.id & f.mask) == (f.id & f.mask);
    });
    if (!pass) return;
  }
  rx_.push_back(frame);
}

FakeCanEndpoint& FakeCanNetwork::endpoint() {
  endpoints_.push_back(std::make_unique<FakeCanEndpoint>(*this, name_));
  return *endpoints_.back();
}

void FakeCanNetwork::inject(const CanFrame& frame) {
  for (auto& e : endpoints_) e->deliver(frame);
}

bool FakeCanNetwork::transmit(const FakeCanEndpoint* from, const CanFrame& frame) {
  if (send_fails_) return false;
  log_.push_back(frame);
  for (auto& e : endpoints_)
    if (e.get() != from) e->deliver(frame);
  return true;
}

}  // namespace walknet
