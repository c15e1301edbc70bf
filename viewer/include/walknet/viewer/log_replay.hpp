#pragma once
// An LCM log file (what lcm-logger and scripts/walk write) played at the pace it was
// recorded, through the project's bounds-checked log reader (a damaged or hostile file is
// read as far as it can be). walknet_view --log hands each event to its bus, where it
// passes the same checks as a datagram from the network. Time is injected.

#include <fstream>
#include <functional>
#include <optional>
#include <string>

#include "walknet/analysis/lcm_log_file.hpp"
#include "walknet/clock.hpp"

namespace walknet::viewer {

class LogReplay {
 public:
  // speed: 2 plays twice as fast; loop: from the start again at the end. Throws
  // std::runtime_error if the file cannot be opened.
  LogReplay(std::string path, double speed, bool loop, const Clock& clock);

  // Passes every event that is due now to `emit`, in the log's order; false once the log
  // has ended (never while looping, unless it holds no event). At the end of a loop it
  // starts again and returns: the first events come with the next call.
  bool play(const std::function<void(const analysis::LcmLogEvent&)>& emit);
  // How long until the next event is due (zero if one is due, or at the end).
  Duration untilNext() const;
  std::uint64_t loops() const { return loops_; }

 private:
  void open();
  bool readNext();

  std::string path_;
  double speed_;
  bool loop_;
  const Clock& clock_;
  std::ifstream file_;
  std::optional<analysis::LcmLogReader> reader_;
  std::optional<analysis::LcmLogEvent> next_;
  std::int64_t first_us_ = 0;
  TimePoint start_{};
  std::uint64_t loops_ = 0;
  bool any_event_ = false;
};

}  // namespace walknet::viewer
