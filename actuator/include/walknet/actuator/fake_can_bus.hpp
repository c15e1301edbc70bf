#pragma once
// An in-process CAN network for unit tests: every frame one endpoint sends reaches every
// other endpoint (not the sender itself, as with SocketCAN's default of no
// CAN_RAW_RECV_OWN_MSGS), after that endpoint's filters; the network logs all traffic,
// and tests can inject frames (e.g. error frames) or make sending fail.

#include <deque>
#include <memory>
#include <vector>

#include "walknet/actuator/can_bus.hpp"

namespace walknet {

class FakeCanNetwork;

class FakeCanEndpoint final : public CanBus {
 public:
  FakeCanEndpoint(FakeCanNetwork& network, std::string name) : network_(network), name_(std::move(name)) {}
  const std::string& name() const override { return name_; }
  bool send(const CanFrame& frame) override;
  std::size_t receive(std::vector<CanFrame>& out) override;
  bool waitReadable(std::chrono::milliseconds) override { return !rx_.empty(); }
  void setFilters(const std::vector<CanFilter>& filters) override { filters_ = filters; filtered_ = true; }

  // Delivers `frame` to this endpoint as if it came from the wire.
  void deliver(const CanFrame& frame);
  std::size_t pending() const { return rx_.size(); }

 private:
  FakeCanNetwork& network_;
  std::string name_;
  std::deque<CanFrame> rx_;
  std::vector<CanFilter> filters_;
  bool filtered_ = false;
};

class FakeCanNetwork {
 public:
  explicit FakeCanNetwork(std::string name = "fake0") : name_(std::move(name)) {}
  // A new endpoint (a socket on this bus); it lives as long as the network.
  FakeCanEndpoint& endpoint();
  // Puts `frame` on the wire from outside any endpoint (e.g. an error frame).
  void inject(const CanFrame& frame);
  // Every frame sent by any endpoint, in order.
  const std::vector<CanFrame>& log() const { return log_; }
  void clearLog() { log_.clear(); }
  // While true, send() fails as on a full transmit queue or a bus-off controller.
  void setSendFails(bool fails) { send_fails_ = fails; }

 private:
  friend class FakeCanEndpoint;
  bool transmit(const FakeCanEndpoint* from, const CanFrame& frame);

  std::string name_;
  std::vector<std::unique_ptr<FakeCanEndpoint>> endpoints_;
  std::vector<CanFrame> log_;
  bool send_fails_ = false;
};

}  // namespace walknet
