#include "walknet/program/realtime.hpp"

#include <sched.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace walknet {
namespace {

std::string permissionHint(int error) {
  if (error != EPERM) return "";
  return " (run as root, give the program CAP_SYS_NICE and CAP_IPC_LOCK with setcap, or raise the rtprio and "
         "memlock limits in /etc/security/limits.conf)";
}

}  // namespace

RealtimeResult applyRealtime(const RealtimeOptions& options) {
  RealtimeResult result;
  auto fail = [&result](const std::string& what, int error) {
    result.applied = false;
    if (!result.warning.empty()) result.warning += "; ";
    result.warning += what + ": " + std::strerror(error) + permissionHint(error);
  };
  if (options.priority > 0) {
    sched_param param{};
    param.sched_priority = options.priority;
    if (sched_setscheduler(0, SCHED_FIFO, &param) != 0)
      fail("SCHED_FIFO at priority " + std::to_string(options.priority) + " refused", errno);
  }
  if (options.lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) fail("mlockall refused", errno);
  return result;
}

void applyAndLogRealtime(const RealtimeOptions& options) {
  const RealtimeResult result = applyRealtime(options);
  if (!result.applied) {
    spdlog::warn("{}; running on without it", result.warning);
    return;
  }
  if (options.priority > 0) spdlog::info("SCHED_FIFO at priority {}", options.priority);
  if (options.lock_memory) spdlog::info("memory locked");
}

}  // namespace walknet
