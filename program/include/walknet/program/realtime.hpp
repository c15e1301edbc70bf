#pragma once
// Real-time scheduling for the programs in the control loop (world, bridge, agents,
// supervisor): SCHED_FIFO and locked memory, as options. Under load a normal process waits
// behind every other runnable one for its time slice; a SCHED_FIFO one runs as soon as
// its datagram arrives (docs/performance.md, "Real-time scheduling").

#include <CLI/CLI.hpp>
#include <string>

namespace walknet {

struct RealtimeOptions {
  int priority = 0;          // SCHED_FIFO priority 1-99; 0: the normal scheduler
  bool lock_memory = false;  // mlockall: no page fault in the loop
};

inline void addRealtimeOptions(CLI::App& app, RealtimeOptions& options) {
  app.add_option("--rt-priority", options.priority,
                 "run with SCHED_FIFO at this priority (1-99; 0: the normal scheduler). Needs root or "
                 "CAP_SYS_NICE (or an rtprio limit); without it a warning, and the program runs as normal. "
                 "Default: $WALKNET_RT_PRIORITY, else 0")
      ->envname("WALKNET_RT_PRIORITY")
      ->check(CLI::Range(0, 99));
  app.add_flag("--lock-memory", options.lock_memory,
               "lock all memory in RAM (mlockall), so the loop never waits for a page; needs the same "
               "permission or a memlock limit, else a warning. Default: $WALKNET_LOCK_MEMORY")
      ->envname("WALKNET_LOCK_MEMORY");
}

// What applyRealtime did: `applied` if every requested setting took effect; otherwise
// `warning` says which one failed, why, and what to do. Nothing requested: applied, empty.
struct RealtimeResult {
  bool applied = true;
  std::string warning;
};

// Applies the options to the calling process (every thread it starts later inherits the
// policy). Never throws: a robot without the permission still walks, only with less
// margin under load.
RealtimeResult applyRealtime(const RealtimeOptions& options);

// applyRealtime, then logs what it did (info) or the warning.
void applyAndLogRealtime(const RealtimeOptions& options);

}  // namespace walknet
