#include "walknet/message_bus/process_options.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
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

bool stopRequested() { return g_stop.load(); }

void installStopHandlers() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

}  // namespace walknet
