// The tick latency statistics on hand-made events with known delays: percentiles within
// the histogram's resolution, late and missed counting, re-sent ticks and duplicates, the
// bounded window; and the converters from BODY_STATE and LEG_COMMAND messages.
#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <vector>

#include "walknet/analysis/message_conversion.hpp"
#include "walknet/analysis/tick_latency.hpp"

namespace walknet::analysis {
namespace {

using std::chrono::microseconds;
using std::chrono::milliseconds;
using std::chrono::nanoseconds;

constexpr std::optional<nanoseconds> kLockstep = std::nullopt;

// Tick k published at k * 10 ms.
EventTime publishedAt(std::int64_t tick) { return milliseconds(10 * tick); }

const AgentLatency& agent(const TickLatencyReport& r, LegId leg) { return r.agents[static_cast<std::size_t>(index(leg))]; }

// A percentile is rounded up to its bucket: never below the true value, at most 1/64 above.
void expectWithinResolution(nanoseconds reported, nanoseconds truth) {
  EXPECT_GE(reported.count(), truth.count());
  EXPECT_LE(double(reported.count()), double(truth.count()) * (1.0 + 1.0 / 64.0));
}

TEST(LatencyHistogram, EveryDelayFallsInItsBucketAndBucketsAreNarrow) {
  for (std::uint64_t v : {0ull, 1ull, 127ull, 128ull, 129ull, 255ull, 256ull, 1000ull, 99999ull, 100000ull,
                          123456789ull, 1ull << 40, (1ull << 62) + 12345}) {
    const std::size_t b = LatencyHistogram::bucketOf(v);
    const std::uint64_t low = LatencyHistogram::lowerBound(b), high = LatencyHistogram::lowerBound(b + 1);
    EXPECT_LE(low, v) << v;
    EXPECT_LT(v, high) << v;
    EXPECT_LE(high - low, std::max<std::uint64_t>(1, low / 64)) << v;
  }
}

TEST(TickLatency, PercentilesAndMaximumOfKnownDelays) {
  TickLatencyRecorder recorder;
  // Tick k: L1 answers after (k + 1) us, 1 .. 1000 us; R3 always after 3 ms.
  for (std::int64_t k = 0; k < 1000; ++k) {
    recorder.tickPublished(k, publishedAt(k), kLockstep);
    recorder.commandArrived(LegId::L1, k, publishedAt(k) + microseconds(k + 1));
    recorder.commandArrived(LegId::R3, k, publishedAt(k) + milliseconds(3));
  }
  const TickLatencyReport r = recorder.report();
  EXPECT_EQ(r.ticks, 1000u);
  const LatencyHistogram& l1 = agent(r, LegId::L1).delays;
  EXPECT_EQ(l1.count(), 1000u);
  expectWithinResolution(l1.percentile(0.50), microseconds(500));
  expectWithinResolution(l1.percentile(0.99), microseconds(990));
  expectWithinResolution(l1.percentile(0.999), microseconds(999));
  EXPECT_EQ(l1.max(), microseconds(1000));
  EXPECT_EQ(l1.percentile(1.0), microseconds(1000));
  expectWithinResolution(l1.percentile(0.0), microseconds(1));
  EXPECT_EQ(agent(r, LegId::R3).delays.max(), milliseconds(3));
  expectWithinResolution(agent(r, LegId::R3).delays.percentile(0.5), milliseconds(3));
  // All agents together: half the commands at 3 ms, so the median is L1's largest.
  const AgentLatency all = r.allAgents();
  EXPECT_EQ(all.answered, 2000u);
  expectWithinResolution(all.delays.percentile(0.5), microseconds(1000));
  EXPECT_EQ(all.delays.max(), milliseconds(3));
  // The agents that never answered missed every tick.
  EXPECT_EQ(agent(r, LegId::L2).missed, 1000u);
  EXPECT_EQ(agent(r, LegId::L1).missed, 0u);
  EXPECT_EQ(all.missed, 4000u);
  EXPECT_NEAR(r.tickRate(), 100.0, 1e-9);
}

TEST(TickLatency, InRealTimeACommandAfterThePeriodOrAfterTheNextTickIsLate) {
  TickLatencyRecorder recorder;
  const nanoseconds period = milliseconds(2);
  // Tick 1 came 1.8 ms after tick 0 (the world had started tick 0 late), tick 2 2.3 ms
  // after tick 1 (the world was late publishing it); tick 2 is the last one seen.
  recorder.tickPublished(0, microseconds(0), period);
  recorder.tickPublished(1, microseconds(1800), period);
  recorder.tickPublished(2, microseconds(4100), period);
  recorder.commandArrived(LegId::L1, 0, microseconds(1500));
  recorder.commandArrived(LegId::L2, 0, microseconds(1900));  // after tick 1: the world had stepped
  recorder.commandArrived(LegId::L1, 1, microseconds(1800 + 2000));  // exactly due: in time
  recorder.commandArrived(LegId::L2, 1, microseconds(1800 + 2100));  // after the period, before tick 2
  recorder.commandArrived(LegId::L3, 1, milliseconds(40));
  recorder.commandArrived(LegId::L1, 2, microseconds(4100 + 2000));  // the last tick: its period counts
  recorder.commandArrived(LegId::L2, 2, microseconds(4100 + 2001));
  const TickLatencyReport r = recorder.report();
  EXPECT_EQ(agent(r, LegId::L1).late, 0u);
  EXPECT_EQ(agent(r, LegId::L2).late, 3u);
  EXPECT_EQ(agent(r, LegId::L3).late, 1u);
  EXPECT_EQ(r.allAgents().late, 4u);
  // A late command has its delay measured all the same; it is not missed.
  EXPECT_EQ(agent(r, LegId::L3).delays.max(), milliseconds(40) - microseconds(1800));
  EXPECT_EQ(agent(r, LegId::L3).missed, 2u);  // ticks 0 and 2
  ASSERT_TRUE(r.period);
  EXPECT_EQ(*r.period, period);
}

TEST(TickLatency, InLockstepNothingIsLate) {
  TickLatencyRecorder recorder;
  recorder.tickPublished(0, milliseconds(0), kLockstep);
  recorder.commandArrived(LegId::L1, 0, milliseconds(40));
  recorder.tickPublished(1, milliseconds(41), kLockstep);
  recorder.commandArrived(LegId::L1, 1, milliseconds(900));
  const TickLatencyReport r = recorder.report();
  EXPECT_EQ(agent(r, LegId::L1).late, 0u);
  EXPECT_EQ(agent(r, LegId::L1).answered, 2u);
  EXPECT_EQ(agent(r, LegId::L1).delays.max(), milliseconds(859));
  EXPECT_FALSE(r.period);
}

TEST(TickLatency, MissedTicksAreCountedPerAgent) {
  TickLatencyRecorder recorder;
  for (std::int64_t k = 0; k < 10; ++k) {
    recorder.tickPublished(k, publishedAt(k), kLockstep);
    for (LegId leg : kAllLegs)
      if (!(leg == LegId::L3 && (k == 3 || k == 7))) recorder.commandArrived(leg, k, publishedAt(k) + microseconds(200));
  }
  const TickLatencyReport r = recorder.report();
  EXPECT_EQ(agent(r, LegId::L3).missed, 2u);
  EXPECT_EQ(agent(r, LegId::L3).answered, 8u);
  for (LegId leg : {LegId::L1, LegId::L2, LegId::R1, LegId::R2, LegId::R3}) {
    EXPECT_EQ(agent(r, leg).missed, 0u) << name(leg);
    EXPECT_EQ(agent(r, leg).answered, 10u) << name(leg);
  }
  EXPECT_EQ(r.ticks_not_seen, 0u);
}

TEST(TickLatency, AReSentTickKeepsItsFirstPublicationAndASecondAnswerIsADuplicate) {
  TickLatencyRecorder recorder;
  recorder.tickPublished(5, milliseconds(100), kLockstep);
  recorder.tickPublished(5, milliseconds(300), kLockstep);  // the world re-sent it
  recorder.commandArrived(LegId::R2, 5, milliseconds(350));
  recorder.commandArrived(LegId::R2, 5, milliseconds(351));  // the agent answered the re-send too
  const TickLatencyReport r = recorder.report();
  EXPECT_EQ(r.ticks, 1u);
  EXPECT_EQ(r.resent_ticks, 1u);
  EXPECT_EQ(agent(r, LegId::R2).delays.max(), milliseconds(250));
  EXPECT_EQ(agent(r, LegId::R2).duplicates, 1u);
  EXPECT_EQ(agent(r, LegId::R2).answered, 1u);
}

TEST(TickLatency, TicksThatLeaveTheWindowAreJudgedAndTheirLateCommandsCountedApart) {
  TickLatencyRecorder recorder(4);
  for (std::int64_t k = 0; k < 6; ++k) recorder.tickPublished(k, publishedAt(k), kLockstep);
  // Ticks 0 and 1 left the window (4 ticks) when ticks 4 and 5 came: judged missed.
  recorder.commandArrived(LegId::L1, 0, publishedAt(6));
  recorder.commandArrived(LegId::L1, 5, publishedAt(5) + microseconds(100));
  recorder.commandArrived(LegId::L1, 99, publishedAt(6));  // a tick never seen
  const TickLatencyReport r = recorder.report();
  EXPECT_EQ(r.ticks, 6u);
  EXPECT_EQ(r.commands_without_tick, 2u);
  EXPECT_EQ(agent(r, LegId::L1).answered, 1u);
  EXPECT_EQ(agent(r, LegId::L1).missed, 5u);
  // A re-send of a judged tick is no new tick.
  recorder.tickPublished(0, publishedAt(7), kLockstep);
  EXPECT_EQ(recorder.report().ticks, 6u);
  EXPECT_EQ(recorder.report().resent_ticks, 1u);
}

TEST(TickLatency, GapsInTheTickNumbersAreTicksNotSeen) {
  TickLatencyRecorder recorder;
  for (std::int64_t k : {10, 11, 13, 16}) recorder.tickPublished(k, publishedAt(k), kLockstep);
  const TickLatencyReport r = recorder.report();
  EXPECT_EQ(r.first_tick, 10);
  EXPECT_EQ(r.last_tick, 16);
  EXPECT_EQ(r.ticks, 4u);
  EXPECT_EQ(r.ticks_not_seen, 3u);
}

// The counts of one bin's row of the text's histogram (L1 .. R3, all); empty without one.
std::vector<long> histogramRow(const std::string& text, const std::string& bin) {
  std::istringstream lines(text);
  std::vector<long> counts;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(bin + "  ", 0) != 0) continue;
    std::istringstream numbers(line.substr(bin.size()));
    for (long n; numbers >> n;) counts.push_back(n);
  }
  return counts;
}

TEST(TickLatency, ReportTextAndPictureShowEveryAgent) {
  TickLatencyRecorder recorder;
  // 500 Hz; tick 50's commands come 3 ms late.
  for (std::int64_t k = 0; k < 100; ++k) recorder.tickPublished(k, milliseconds(2 * k), milliseconds(2));
  for (std::int64_t k = 0; k < 100; ++k)
    for (LegId leg : kAllLegs)
      recorder.commandArrived(leg, k, milliseconds(2 * k) + microseconds(k == 50 ? 3000 : 300 + 10 * index(leg)));
  const TickLatencyReport r = recorder.report();
  const std::string text = latencyReportText(r, "title line");
  EXPECT_EQ(text.rfind("title line\n", 0), 0u);
  for (LegId leg : kAllLegs) EXPECT_NE(text.find("\n" + std::string(name(leg)) + " "), std::string::npos) << name(leg);
  EXPECT_NE(text.find("\nall "), std::string::npos);
  EXPECT_NE(text.find("period 2.000 ms, late: after the next tick was due"), std::string::npos) << text;
  // Six late commands (tick 50), in the 2-5 ms bin of the histogram; the others at 300-350 us.
  EXPECT_EQ(r.allAgents().late, 6u);
  EXPECT_EQ(histogramRow(text, "2 ms - 5 ms"), (std::vector<long>{1, 1, 1, 1, 1, 1, 6})) << text;
  EXPECT_EQ(histogramRow(text, "200 us - 500 us"), (std::vector<long>{99, 99, 99, 99, 99, 99, 594})) << text;
  EXPECT_TRUE(histogramRow(text, "500 us - 1 ms").empty()) << "empty bins are left out";

  const std::string svg = latencyHistogramSvg(r, "title line");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  for (LegId leg : kAllLegs) EXPECT_NE(svg.find(">" + std::string(name(leg)) + "</text>"), std::string::npos);
  EXPECT_NE(svg.find("period 2"), std::string::npos);
  EXPECT_NE(svg.find("title line"), std::string::npos);
}

// Three seconds at 500 Hz. In second 1 the world publishes nothing for 40 ms (a stall of
// the machine: ticks 700-719 are not published) and the next tick's commands come late; in
// second 2 one agent is late on its own, the world on time.
TEST(TickLatency, LateCommandsAreToldBySecondBesideTheWorldsLongestWait) {
  TickLatencyRecorder recorder;
  for (std::int64_t k = 0; k < 1500; ++k) {
    if (k >= 700 && k < 720) continue;
    recorder.tickPublished(k, milliseconds(2 * k), milliseconds(2));
    for (LegId leg : kAllLegs) {
      const bool late = (k == 720) || (k == 1200 && leg == LegId::R2);
      recorder.commandArrived(leg, k, milliseconds(2 * k) + microseconds(late ? 2500 : 400));
    }
  }
  const TickLatencyReport r = recorder.report();
  ASSERT_EQ(r.seconds.size(), 3u);
  const RunSecond& s0 = r.seconds.at(0);
  const RunSecond& s1 = r.seconds.at(1);
  const RunSecond& s2 = r.seconds.at(2);
  EXPECT_EQ(s0.ticks, 500u);
  EXPECT_EQ(s1.ticks, 480u);
  EXPECT_EQ(s2.ticks, 500u);
  EXPECT_EQ(s0.longest_gap, milliseconds(2));
  EXPECT_EQ(s1.longest_gap, milliseconds(42)) << "tick 699 at 1.398 s, tick 720 at 1.440 s";
  EXPECT_EQ(s2.longest_gap, milliseconds(2));
  EXPECT_EQ(s0.late, 0u);
  EXPECT_EQ(s1.late, 6u);
  EXPECT_EQ(s2.late, 1u);

  const LateByStall split = lateByStall(r, milliseconds(10));
  EXPECT_EQ(split.seconds, 3u);
  EXPECT_EQ(split.stalled_seconds, 1u);
  EXPECT_EQ(split.late, 7u);
  EXPECT_EQ(split.late_in_stalled_seconds, 6u);
  const std::string text = latencyReportText(r, "t");
  EXPECT_NE(text.find("world stalls (a tick >= 5 periods after the one before) in 1 of 3 seconds; late commands in "
                      "those seconds: 6 of 7"),
            std::string::npos)
      << text;

  const std::string csv = runSecondsCsv(r, {{"steal_percent", {{1, 12.5}, {2, 0.25}}}});
  EXPECT_EQ(csv,
            "second,ticks,late,longest_gap_ms,steal_percent\n"
            "0,500,0,2.000,\n"
            "1,480,6,42.000,12.500\n"
            "2,500,1,2.000,0.250\n");
}

TEST(TickLatencyMessages, BodyStateGivesTheTickAndInRealTimeItsPeriod) {
  body_state_t first{}, second{};
  first.tick = 7;
  first.utime = 70'000;
  second.tick = 9;
  second.utime = 90'000;
  std::string why;
  second.lockstep = true;
  auto event = toTickEvent(second, first, 0.0, why);
  ASSERT_TRUE(event);
  EXPECT_EQ(event->tick, 9);
  EXPECT_FALSE(event->period) << "lockstep: nothing is due";
  second.lockstep = false;
  event = toTickEvent(second, first, 0.0, why);
  ASSERT_TRUE(event && event->period);
  EXPECT_EQ(*event->period, milliseconds(10)) << "the world's step: 20 ms over two ticks";
  event = toTickEvent(second, first, 500.0, why);
  ASSERT_TRUE(event && event->period);
  EXPECT_EQ(*event->period, milliseconds(2)) << "--rate wins";
  event = toTickEvent(second, std::nullopt, 0.0, why);
  ASSERT_TRUE(event);
  EXPECT_FALSE(event->period) << "no earlier tick to compare";
}

TEST(TickLatencyMessages, HostileTicksAndTimesNeitherOverflowNorPass) {
  body_state_t previous{}, msg{};
  std::string why;
  msg.tick = -1;
  EXPECT_FALSE(toTickEvent(msg, std::nullopt, 0.0, why));
  EXPECT_NE(why.find("below 0"), std::string::npos);
  // utime from the most negative to the largest value over one tick: no period, no overflow.
  previous.tick = 0;
  previous.utime = std::numeric_limits<std::int64_t>::min();
  msg.tick = 1;
  msg.utime = std::numeric_limits<std::int64_t>::max();
  auto event = toTickEvent(msg, previous, 0.0, why);
  ASSERT_TRUE(event);
  EXPECT_FALSE(event->period);
  // Time running backwards gives no period either.
  previous.utime = 50;
  msg.utime = 10;
  event = toTickEvent(msg, previous, 0.0, why);
  ASSERT_TRUE(event);
  EXPECT_FALSE(event->period);
}

TEST(TickLatencyMessages, ACommandMustNameItsChannelsLegAndATick) {
  leg_command_t msg{};
  msg.leg = 4;
  msg.tick = 12;
  std::string why;
  const auto tick = toCommandTick(LegId::R2, msg, why);
  ASSERT_TRUE(tick);
  EXPECT_EQ(*tick, 12);
  EXPECT_FALSE(toCommandTick(LegId::L1, msg, why));
  EXPECT_EQ(why, "leg field is 4, expected 0");
  msg.tick = -3;
  EXPECT_FALSE(toCommandTick(LegId::R2, msg, why));
  EXPECT_NE(why.find("below 0"), std::string::npos);
}

}  // namespace
}  // namespace walknet::analysis
