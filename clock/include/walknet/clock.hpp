#pragma once
// Time is injected: cores and watchdogs read a Clock, only a main() picks the real one.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <ctime>

namespace walknet {

using Duration = std::chrono::nanoseconds;
using TimePoint = std::chrono::time_point<std::chrono::steady_clock, Duration>;

class Clock {
 public:
  virtual ~Clock() = default;
  // Monotonic time, for timeouts and rates.
  virtual TimePoint now() const = 0;
};

class SteadyClock final : public Clock {
 public:
  TimePoint now() const override { return std::chrono::steady_clock::now(); }
};

// A clock that moves only when told to, for exact tests of timeouts.
class FakeClock final : public Clock {
 public:
  TimePoint now() const override { return now_; }
  void advance(Duration d) { now_ += d; }
  void set(TimePoint t) { now_ = t; }

 private:
  TimePoint now_{};
};

// Microseconds since the Unix epoch, for the utime of messages stamped with wall time.
inline int64_t wallClockUtime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Nanoseconds since the Unix epoch (MCAP's and Foxglove's log times).
inline std::uint64_t wallClockNs() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

inline double seconds(Duration d) { return std::chrono::duration<double>(d).count(); }
inline Duration fromSeconds(double s) {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}

// A wait's timeout for ppoll() and the like, rounded up to the microsecond (a wait of a
// few hundred microseconds must not become zero or a millisecond); negative: zero.
inline std::timespec timespecOf(Duration timeout) {
  const auto us = std::max<std::int64_t>(0, std::chrono::ceil<std::chrono::microseconds>(timeout).count());
  return {static_cast<std::time_t>(us / 1000000), static_cast<long>(us % 1000000) * 1000};
}

}  // namespace walknet
