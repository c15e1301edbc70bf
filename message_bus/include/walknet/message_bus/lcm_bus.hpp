#pragma once
// The LCM transport of MessageBus: udpm:// in LCM's wire format by walknet's own checked
// socket code (lcm_packet.hpp), memq:// and LCM's other providers by LCM's library. This
// header does not include LCM; lcm_bus.cpp is the one file of the project that does.

#include <memory>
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
  int handle(std::chrono::milliseconds timeout) override;


 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string url_;
};

}  // namespace walknet
