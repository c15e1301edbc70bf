// --rt-priority and --lock-memory: applied where the process may, a warning (never a
// failure) where it may not. Each case runs in a child process, so the test runner's own
// scheduling is left alone.
#include <gtest/gtest.h>

#include <sched.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <functional>

#include "walknet/program/realtime.hpp"

namespace walknet {
namespace {

// Runs `body` in a child; its exit code (0: every check in it held).
int inChild(const std::function<int()>& body) {
  const pid_t pid = fork();
  if (pid == 0) _exit(body());
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100;
}

TEST(Realtime, NothingRequestedChangesNothing) {
  EXPECT_EQ(inChild([] {
              const RealtimeResult r = applyRealtime({});
              return r.applied && r.warning.empty() && sched_getscheduler(0) == SCHED_OTHER ? 0 : 1;
            }),
            0);
}

// Root (as in CI) gets SCHED_FIFO; a user without the permission gets the warning and the
// normal scheduler. Either way the result says what happened, and the scheduler agrees.
TEST(Realtime, TheResultSaysWhetherTheProcessRunsOnSchedFifo) {
  EXPECT_EQ(inChild([] {
              const RealtimeResult r = applyRealtime({15, true});
              sched_param param{};
              sched_getparam(0, &param);
              const bool fifo = sched_getscheduler(0) == SCHED_FIFO && param.sched_priority == 15;
              if (geteuid() == 0 && !r.applied) return 2;
              return r.applied == fifo && r.applied == r.warning.empty() ? 0 : 1;
            }),
            0);
}

TEST(Realtime, WithoutThePermissionItWarnsAndRunsOnAsNormal) {
  if (geteuid() != 0) GTEST_SKIP() << "dropping to another user needs root";
  EXPECT_EQ(inChild([] {
              if (setgid(65534) != 0 || setuid(65534) != 0) return 3;  // nobody: no rtprio, no CAP_SYS_NICE
              const RealtimeResult r = applyRealtime({15, false});
              if (r.applied || sched_getscheduler(0) != SCHED_OTHER) return 1;
              return r.warning.find("SCHED_FIFO at priority 15 refused") != std::string::npos &&
                             r.warning.find("CAP_SYS_NICE") != std::string::npos
                         ? 0
                         : 2;
            }),
            0);
}

}  // namespace
}  // namespace walknet
