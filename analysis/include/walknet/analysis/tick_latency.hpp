#pragma once
// Tick latency: for every world tick, the time from the world publishing it (its BODY_STATE,
// the first message of a tick) to each leg agent's command for that tick arriving, as one
// observer on the bus sees both. Pure: it takes timestamped events and gives statistics,
// a text report and an SVG histogram; walknet_latency feeds it from the bus (the
// converters are in message_conversion.hpp), the tests from hand-made events.
//
// Per agent: percentiles and the maximum of the delay, a histogram, the late commands and
// the missed ticks (no command at all). Late, only in real time (a tick that carries its
// period): the command arrived after the next tick was due — one period after this tick's
// publication, or the next tick's publication if that came first. The world steps at or
// before both, so these are commands it surely stepped without: a lower bound of its own
// count, which also holds the ones that came just before it published (sim_kinematic's
// "missing"). Memory is bounded: the
// delays go into a histogram of relative resolution 1/64, and at most `window_ticks`
// ticks wait for their commands — older ones are judged when a newer tick pushes them out.

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "walknet/legs.hpp"

namespace walknet::analysis {

// Time of an event on one monotonic clock of the caller's choosing (the receive time).
using EventTime = std::chrono::nanoseconds;

// Delays in nanoseconds, exact below 128 ns and within 1/64 above: bucket i covers
// [lowerBound(i), lowerBound(i + 1)).
class LatencyHistogram {
 public:
  void add(std::chrono::nanoseconds delay);
  void merge(const LatencyHistogram& other);
  std::uint64_t count() const { return count_; }
  std::chrono::nanoseconds max() const { return max_; }
  // The smallest bucket bound v with at least `fraction` of the delays below it
  // (nearest rank, rounded up to its bucket, never above max()); 0 when empty.
  std::chrono::nanoseconds percentile(double fraction) const;
  // Delays in [from, to), counted by bucket (a bucket counts where its lower bound falls).
  std::uint64_t countBetween(std::chrono::nanoseconds from, std::chrono::nanoseconds to) const;

  static std::size_t bucketOf(std::uint64_t ns);
  static std::uint64_t lowerBound(std::size_t bucket);

 private:
  std::vector<std::uint64_t> buckets_;
  std::uint64_t count_ = 0;
  std::chrono::nanoseconds max_{0};
};

struct AgentLatency {
  std::uint64_t answered = 0;    // ticks with a command of this agent
  std::uint64_t late = 0;        // of them, arrived after the next tick was due (real time only)
  std::uint64_t missed = 0;      // ticks without a command of this agent
  std::uint64_t duplicates = 0;  // further commands for a tick already answered (re-sent ticks)
  LatencyHistogram delays;       // from the tick's publication to the first command
};

// One second of the run on the clock of the event times (whole seconds of it, e.g. Unix
// seconds for the kernel's arrival stamps): where in time the late commands fall, beside
// the world's own pace, so that a stall of the whole machine (no tick published for many
// periods) is told from an agent that was slow on its own.
struct RunSecond {
  std::uint64_t ticks = 0;                 // new ticks published in this second
  std::uint64_t late = 0;                  // late commands for those ticks, all agents
  std::chrono::nanoseconds longest_gap{0};  // the longest wait for a tick published in it, since the one before
};

struct TickLatencyReport {
  std::uint64_t ticks = 0;                  // distinct ticks seen
  std::uint64_t resent_ticks = 0;           // publications of a tick already seen (lockstep re-sends)
  std::uint64_t ticks_not_seen = 0;         // gaps in the tick numbers between the first and the last seen
  std::uint64_t commands_without_tick = 0;  // for a tick never seen, or one already judged
  std::int64_t first_tick = -1, last_tick = -1;
  EventTime first_published{0}, last_published{0};
  std::optional<std::chrono::nanoseconds> period;  // of the last tick that carried one
  std::array<AgentLatency, kLegCount> agents;
  std::map<std::int64_t, RunSecond> seconds;  // by whole second of the event clock

  AgentLatency allAgents() const;
  // Ticks per second between the first and the last tick seen; 0 with fewer than two.
  double tickRate() const;
};

class TickLatencyRecorder {
 public:
  // At most this many ticks wait for their commands: a command more than this many ticks
  // behind the newest tick counts that tick as missed.
  explicit TickLatencyRecorder(std::size_t window_ticks = 4096);

  // The world published `tick` at `at`. `period`: when the next tick is due after this one
  // (real time); none in lockstep, where the world waits and nothing is late. A tick
  // published again keeps its first time; so one recorder measures one run of a world (a
  // restarted world's ticks, numbered from 0 again, would count as re-sent).
  void tickPublished(std::int64_t tick, EventTime at, std::optional<std::chrono::nanoseconds> period);
  // `leg`'s command for `tick` arrived at `at`.
  void commandArrived(LegId leg, std::int64_t tick, EventTime at);

  // Everything so far, the ticks still waiting judged as they stand (a tick without a
  // command yet counts as missed for that agent).
  TickLatencyReport report() const;

 private:
  struct PendingTick {
    EventTime published{0};
    std::optional<std::chrono::nanoseconds> period;
    std::array<std::optional<EventTime>, kLegCount> answered{};
  };
  // Counts the tick at `it` into `into`; the tick after it, if waiting, tells when it ended.
  void judge(std::map<std::int64_t, PendingTick>::const_iterator it, TickLatencyReport& into) const;

  std::size_t window_ticks_;
  std::map<std::int64_t, PendingTick> pending_;
  bool seen_a_tick_ = false;
  std::optional<EventTime> last_new_tick_;  // publication of the newest tick seen
  std::int64_t judged_up_to_ = -1;  // ticks at or below were judged and left the window
  TickLatencyReport judged_;        // the ticks that left the window
};

// Bounds of the histogram's bins in the text and the picture: 1-2-5 steps from 20 us to
// 1 s, then everything slower.
std::vector<std::chrono::nanoseconds> latencyBinEdges();

// A few lines: the ticks, then a table per agent (answered, p50, p99, p99.9, max in ms,
// late, missed) with a row for all agents, then the histogram's counts per bin.
std::string latencyReportText(const TickLatencyReport& report, const std::string& title);

// Late commands split by whether the world itself stalled: those of ticks published in a
// second whose longest wait between two ticks was at least `stall` (for a world at
// 500 Hz with a FIFO priority, nothing of walknet's holds it 10 ms: the whole machine or
// the hypervisor did).
struct LateByStall {
  std::uint64_t late = 0, late_in_stalled_seconds = 0;
  std::uint64_t seconds = 0, stalled_seconds = 0;
};
LateByStall lateByStall(const TickLatencyReport& report, std::chrono::nanoseconds stall);

// The run second by second as CSV: second, ticks, late commands, the longest wait between
// two ticks [ms], then one column per extra series given (e.g. the hypervisor's steal time
// sampled by the caller), empty where it has no value for that second.
std::string runSecondsCsv(const TickLatencyReport& report,
                          const std::vector<std::pair<std::string, std::map<std::int64_t, double>>>& extra = {});

// The histogram as grouped bars per bin, one colour per agent, counts on a log scale.
std::string latencyHistogramSvg(const TickLatencyReport& report, const std::string& title);

}  // namespace walknet::analysis
