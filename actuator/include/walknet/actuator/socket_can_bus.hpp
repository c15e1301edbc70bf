#pragma once
// CanBus over Linux SocketCAN: one CAN_RAW socket per interface, bound to it, non-blocking,
// error frames enabled (CAN_RAW_ERR_FILTER), receive times from SO_TIMESTAMP.

#include <poll.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "walknet/actuator/can_bus.hpp"

namespace walknet {

class SocketCanBus final : public CanBus {
 public:
  // Opens and binds a socket on `interface` (can0, vcan0, ...). Throws std::runtime_error
  // saying what is wrong and what to do: no SocketCAN in the kernel, no such interface,
  // interface down.
  explicit SocketCanBus(std::string interface);
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  const std::string& name() const override { return name_; }
  bool send(const CanFrame& frame) override;
  std::size_t receive(std::vector<CanFrame>& out) override;
  bool waitReadable(std::chrono::milliseconds timeout) override;
  void setFilters(const std::vector<CanFilter>& filters) override;

  int fd() const { return fd_; }

 private:
  std::string name_;
  int fd_ = -1;
};

// The sockets of a program's CAN interfaces: the buses by name (what a joint map's buses
// are looked up in) and one pollfd per socket, to wait on all of them at once.
struct SocketCanBuses {
  std::vector<std::unique_ptr<SocketCanBus>> sockets;
  std::map<std::string, CanBus*> by_name;
  std::vector<pollfd> readable;  // POLLIN on each socket
};
// Opens one SocketCanBus per name (throws as its constructor does).
SocketCanBuses openSocketCanBuses(const std::vector<std::string>& names);

}  // namespace walknet
