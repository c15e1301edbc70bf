#include "walknet/viewer/log_replay.hpp"

#include <cmath>
#include <stdexcept>

namespace walknet::viewer {

LogReplay::LogReplay(std::string path, double speed, bool loop, const Clock& clock)
    : path_(std::move(path)), speed_(speed > 0 ? speed : 1.0), loop_(loop), clock_(clock) {
  open();
}

void LogReplay::open() {
  file_ = std::ifstream(path_, std::ios::binary);
  if (!file_) throw std::runtime_error("cannot open the log " + path_);
  reader_.emplace(file_);
  next_.reset();
  if (readNext()) {
    first_us_ = next_->timestamp_us;
    start_ = clock_.now();
  }
}

bool LogReplay::readNext() {
  analysis::LcmLogEvent event;
  if (!reader_->next(event)) {
    next_.reset();
    return false;
  }
  any_event_ = true;
  next_ = std::move(event);
  return true;
}

Duration LogReplay::untilNext() const {
  if (!next_) return Duration::zero();
  // The logger's clock may step back (a log of several runs): such an event is due at once.
  const auto offset = Duration(std::llround(1000.0 * static_cast<double>(next_->timestamp_us - first_us_) / speed_));
  const Duration left = start_ + offset - clock_.now();
  return left > Duration::zero() ? left : Duration::zero();
}

bool LogReplay::play(const std::function<void(const analysis::LcmLogEvent&)>& emit) {
  while (next_ && untilNext() == Duration::zero()) {
    emit(*next_);
    readNext();
  }
  if (next_) return true;
  if (!loop_ || !any_event_) return false;
  ++loops_;
  open();
  return true;
}

}  // namespace walknet::viewer
