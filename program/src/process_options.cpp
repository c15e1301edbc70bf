#include "walknet/program/process_options.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <memory>

#include "walknet/message_bus/message_auth.hpp"
#include "walknet/message_bus/message_bus.hpp"
#include <csignal>

namespace walknet {
namespace {
std::atomic<bool> g_stop{false};
extern "C" void onStopSignal(int) { g_stop.store(true); }
}  // namespace

void setUpLogging(const std::string& process_name, const std::string& level) {
  spdlog::set_level(spdlog::level::from_str(level));
  spdlog::set_pattern("[%H:%M:%S.%e] [" + process_name + "] [%^%l%$] %v");
}

void applyKey(MessageBus& bus, const BusOptions& options) {
  if (options.key_file.empty()) {
    spdlog::warn("no --key-file: messages are neither signed nor checked, so anyone who can reach the multicast "
                 "group can command this robot (docs/security.md)");
    return;
  }
  auto authenticator = std::make_unique<MessageAuthenticator>(loadAuthKey(options.key_file));
  spdlog::info("messages are signed and checked with key {}", authenticator->keyName());
  bus.setAuthenticator(std::move(authenticator));
}

bool stopRequested() { return g_stop.load(); }

void installStopHandlers() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

}  // namespace walknet
