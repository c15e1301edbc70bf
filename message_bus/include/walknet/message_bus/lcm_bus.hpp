#pragma once
// The LCM transport of MessageBus: udpm:// in LCM's wire format by walknet's own checked
// socket code (lcm_packet.hpp), memq:// and LCM's other providers by LCM's library. This
// header does not include LCM; lcm_bus.cpp is the one file of the project that does.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "walknet/message_bus/message_bus.hpp"

namespace walknet {

class LcmBus final : public MessageBus {
 public:
  // `url` as LCM takes it (udpm://239.255.76.67:7667?ttl=0, memq://, file://...); empty
  // means LCM's own default, which honours LCM_DEFAULT_URL. Throws std::runtime_error
  // with a hint when LCM cannot open it.
  explicit LcmBus(const std::string& url = "");
  ~LcmBus() override;

  void publishRaw(const std::string& channel, const void* data, std::size_t size) override;
  int handle(std::chrono::microseconds timeout) override;

  // From now on, every received message carries the time it arrived: for udpm:// the
  // kernel's stamp of the datagram (SO_TIMESTAMPNS), for LCM's providers LCM's own. A
  // program that measures delays needs it: its own wake-up, late under load, would
  // otherwise shorten every delay it reads in one batch. Linux starts stamping a moment
  // after the first socket asks (up to ~0.1 s); until then a datagram is stamped when read.
  void stampArrivals();
  // The arrival time of the message being delivered (call it in a handler), on the wall
  // clock (since the Unix epoch); none before stampArrivals() or without a stamp.
  std::optional<std::chrono::nanoseconds> arrivalTime() const { return arrival_; }

  // udpm:// datagrams this process has read from its socket. The kernel hands it only
  // those on a channel it subscribes to (lcmChannelFilter) and anything that is not a
  // short message; a pattern subscription (".*") reads them all.
  std::uint64_t datagramsRead() const { return datagrams_read_; }

 private:
  void subscriptionsChanged() override;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string url_;
  bool stamp_arrivals_ = false;
  std::optional<std::chrono::nanoseconds> arrival_;
  std::uint64_t datagrams_read_ = 0;
};

}  // namespace walknet
