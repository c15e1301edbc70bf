#include "walknet/analysis/tick_latency.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "svg_writer.hpp"
#include "walknet/analysis/plots.hpp"

namespace walknet::analysis {
namespace {

using std::chrono::nanoseconds;

// 2^kSubBits exact buckets, then 2^(kSubBits-1) buckets per power of two: a bucket is at
// most 1/64 of its lower bound wide.
constexpr int kSubBits = 7;
constexpr std::uint64_t kExact = 1u << kSubBits;     // 128
constexpr std::uint64_t kPerOctave = kExact / 2;     // 64

int highestBit(std::uint64_t v) { return 63 - __builtin_clzll(v); }

double milliseconds(nanoseconds d) { return std::chrono::duration<double, std::milli>(d).count(); }

std::int64_t secondOf(EventTime t) { return std::chrono::floor<std::chrono::seconds>(t).count(); }

std::string binLabel(nanoseconds edge) {
  const auto us = std::chrono::duration_cast<std::chrono::microseconds>(edge).count();
  if (us < 1000) return std::to_string(us) + " us";
  if (us < 1000000) return std::to_string(us / 1000) + " ms";
  return std::to_string(us / 1000000) + " s";
}

// "< 20 us", "20-50 us", ..., ">= 1 s": the label of bin i of latencyBinEdges().
std::string binName(const std::vector<nanoseconds>& edges, std::size_t i) {
  if (i == 0) return "< " + binLabel(edges[0]);
  if (i == edges.size()) return ">= " + binLabel(edges.back());
  return binLabel(edges[i - 1]) + " - " + binLabel(edges[i]);
}

std::uint64_t binCount(const LatencyHistogram& h, const std::vector<nanoseconds>& edges, std::size_t i) {
  const nanoseconds from = i == 0 ? nanoseconds(0) : edges[i - 1];
  const nanoseconds to = i == edges.size() ? nanoseconds::max() : edges[i];
  return h.countBetween(from, to);
}

}  // namespace

std::size_t LatencyHistogram::bucketOf(std::uint64_t ns) {
  if (ns < kExact) return static_cast<std::size_t>(ns);
  const int shift = highestBit(ns) - (kSubBits - 1);  // leaves the top kSubBits bits: 64..127
  return static_cast<std::size_t>(kExact + (shift - 1) * kPerOctave + ((ns >> shift) - kPerOctave));
}

std::uint64_t LatencyHistogram::lowerBound(std::size_t bucket) {
  if (bucket < kExact) return bucket;
  const std::size_t above = bucket - kExact;
  const int shift = static_cast<int>(above / kPerOctave) + 1;
  return (kPerOctave + above % kPerOctave) << shift;
}

void LatencyHistogram::add(nanoseconds delay) {
  // A delay below zero (an event stamped before its tick, e.g. clocks of two hosts) is 0.
  const std::uint64_t ns = static_cast<std::uint64_t>(std::max<std::int64_t>(0, delay.count()));
  const std::size_t b = bucketOf(ns);
  if (buckets_.size() <= b) buckets_.resize(b + 1, 0);
  ++buckets_[b];
  ++count_;
  max_ = std::max(max_, nanoseconds(ns));
}

void LatencyHistogram::merge(const LatencyHistogram& other) {
  if (buckets_.size() < other.buckets_.size()) buckets_.resize(other.buckets_.size(), 0);
  for (std::size_t b = 0; b < other.buckets_.size(); ++b) buckets_[b] += other.buckets_[b];
  count_ += other.count_;
  max_ = std::max(max_, other.max_);
}

nanoseconds LatencyHistogram::percentile(double fraction) const {
  if (count_ == 0) return nanoseconds(0);
  const auto rank = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::ceil(std::clamp(fraction, 0.0, 1.0) * double(count_) - 1e-9)));
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b < buckets_.size(); ++b) {
    seen += buckets_[b];
    if (seen >= rank) return std::min(max_, nanoseconds(static_cast<std::int64_t>(lowerBound(b + 1) - 1)));
  }
  return max_;
}

std::uint64_t LatencyHistogram::countBetween(nanoseconds from, nanoseconds to) const {
  std::uint64_t n = 0;
  for (std::size_t b = 0; b < buckets_.size(); ++b) {
    const auto low = static_cast<std::int64_t>(lowerBound(b));
    if (low >= from.count() && low < to.count()) n += buckets_[b];
  }
  return n;
}

AgentLatency TickLatencyReport::allAgents() const {
  AgentLatency all;
  for (const AgentLatency& a : agents) {
    all.answered += a.answered;
    all.late += a.late;
    all.missed += a.missed;
    all.duplicates += a.duplicates;
    all.delays.merge(a.delays);
  }
  return all;
}

double TickLatencyReport::tickRate() const {
  const double span = std::chrono::duration<double>(last_published - first_published).count();
  return ticks >= 2 && span > 0 ? double(ticks - 1) / span : 0.0;
}

TickLatencyRecorder::TickLatencyRecorder(std::size_t window_ticks) : window_ticks_(std::max<std::size_t>(1, window_ticks)) {}

void TickLatencyRecorder::tickPublished(std::int64_t tick, EventTime at, std::optional<nanoseconds> period) {
  if (tick <= judged_up_to_ || pending_.count(tick)) {
    ++judged_.resent_ticks;
    return;
  }
  PendingTick& p = pending_[tick];
  p.published = at;
  p.period = period;
  RunSecond& second = judged_.seconds[secondOf(at)];
  ++second.ticks;
  if (last_new_tick_) second.longest_gap = std::max(second.longest_gap, at - *last_new_tick_);
  last_new_tick_ = at;
  if (!seen_a_tick_) {
    seen_a_tick_ = true;
    judged_.first_tick = judged_.last_tick = tick;
    judged_.first_published = judged_.last_published = at;
  }
  judged_.first_tick = std::min(judged_.first_tick, tick);
  judged_.last_tick = std::max(judged_.last_tick, tick);
  judged_.first_published = std::min(judged_.first_published, at);
  judged_.last_published = std::max(judged_.last_published, at);
  if (period) judged_.period = period;
  while (pending_.size() > window_ticks_) {
    judge(pending_.begin(), judged_);
    judged_up_to_ = pending_.begin()->first;
    pending_.erase(pending_.begin());
  }
}

void TickLatencyRecorder::commandArrived(LegId leg, std::int64_t tick, EventTime at) {
  auto it = pending_.find(tick);
  if (it == pending_.end()) {
    ++judged_.commands_without_tick;
    return;
  }
  auto& answered = it->second.answered[static_cast<std::size_t>(index(leg))];
  if (answered)
    ++judged_.agents[static_cast<std::size_t>(index(leg))].duplicates;
  else
    answered = at;
}

void TickLatencyRecorder::judge(std::map<std::int64_t, PendingTick>::const_iterator it,
                                TickLatencyReport& into) const {
  const PendingTick& tick = it->second;
  // In real time the world steps on its own clock, which no observer sees; it has stepped
  // by the time it publishes the next tick, and by one period after it published this one
  // (it publishes at or after each step's due time). The earlier of the two.
  std::optional<EventTime> deadline;
  if (tick.period) {
    deadline = tick.published + *tick.period;
    const auto next = std::next(it);
    if (next != pending_.end() && next->first == it->first + 1) deadline = std::min(*deadline, next->second.published);
  }
  ++into.ticks;
  for (std::size_t i = 0; i < kLegCount; ++i) {
    AgentLatency& agent = into.agents[i];
    if (!tick.answered[i]) {
      ++agent.missed;
      continue;
    }
    const nanoseconds delay = *tick.answered[i] - tick.published;
    ++agent.answered;
    agent.delays.add(delay);
    if (deadline && *tick.answered[i] > *deadline) {
      ++agent.late;
      ++into.seconds[secondOf(tick.published)].late;
    }
  }
}

TickLatencyReport TickLatencyRecorder::report() const {
  TickLatencyReport r = judged_;
  for (auto it = pending_.begin(); it != pending_.end(); ++it) judge(it, r);
  if (r.ticks > 0) r.ticks_not_seen = static_cast<std::uint64_t>(r.last_tick - r.first_tick + 1) - r.ticks;
  return r;
}

std::vector<nanoseconds> latencyBinEdges() {
  std::vector<nanoseconds> edges;
  for (std::int64_t decade = 10000; decade <= 100000000; decade *= 10)
    for (std::int64_t m : {2, 5, 10}) edges.push_back(nanoseconds(decade * m));
  return edges;  // 20 us, 50 us, 100 us, ..., 500 ms, 1 s
}

std::string latencyReportText(const TickLatencyReport& report, const std::string& title) {
  std::ostringstream out;
  char line[200];
  out << title << "\n";
  std::snprintf(line, sizeof line, "ticks %llu (%llu not seen, %llu re-sent) at %.1f ticks/s; ",
                static_cast<unsigned long long>(report.ticks), static_cast<unsigned long long>(report.ticks_not_seen),
                static_cast<unsigned long long>(report.resent_ticks), report.tickRate());
  out << line;
  if (report.period)
    std::snprintf(line, sizeof line, "period %.3f ms, late: after the next tick was due", milliseconds(*report.period));
  else
    std::snprintf(line, sizeof line, "lockstep: nothing is late");
  out << line << "; commands for no waiting tick " << report.commands_without_tick << "\n";
  out << "agent  answered    p50 ms    p99 ms  p99.9 ms    max ms      late    missed  duplicates\n";
  auto row = [&](const std::string& name, const AgentLatency& a) {
    std::snprintf(line, sizeof line, "%-5s %9llu %9.3f %9.3f %9.3f %9.3f %9llu %9llu %11llu\n", name.c_str(),
                  static_cast<unsigned long long>(a.answered), milliseconds(a.delays.percentile(0.50)),
                  milliseconds(a.delays.percentile(0.99)), milliseconds(a.delays.percentile(0.999)),
                  milliseconds(a.delays.max()), static_cast<unsigned long long>(a.late),
                  static_cast<unsigned long long>(a.missed), static_cast<unsigned long long>(a.duplicates));
    out << line;
  };
  for (LegId leg : kAllLegs) row(std::string(name(leg)), report.agents[static_cast<std::size_t>(index(leg))]);
  const AgentLatency all = report.allAgents();
  row("all", all);
  if (report.period) {
    // A world that kept no tick for five periods was itself held: its FIFO thread by the
    // kernel or the hypervisor, its normal one by anything.
    const LateByStall split = lateByStall(report, *report.period * 5);
    std::snprintf(line, sizeof line,
                  "world stalls (a tick >= 5 periods after the one before) in %llu of %llu seconds; "
                  "late commands in those seconds: %llu of %llu\n",
                  static_cast<unsigned long long>(split.stalled_seconds), static_cast<unsigned long long>(split.seconds),
                  static_cast<unsigned long long>(split.late_in_stalled_seconds),
                  static_cast<unsigned long long>(split.late));
    out << line;
  }
  const auto edges = latencyBinEdges();
  out << "histogram, commands by delay from the tick's publication:\n";
  out << "delay                 L1      L2      L3      R1      R2      R3     all\n";
  for (std::size_t i = 0; i <= edges.size(); ++i) {
    if (binCount(all.delays, edges, i) == 0) continue;
    std::snprintf(line, sizeof line, "%-17s", binName(edges, i).c_str());
    out << line;
    for (const AgentLatency& a : report.agents) {
      std::snprintf(line, sizeof line, " %7llu", static_cast<unsigned long long>(binCount(a.delays, edges, i)));
      out << line;
    }
    std::snprintf(line, sizeof line, " %7llu\n", static_cast<unsigned long long>(binCount(all.delays, edges, i)));
    out << line;
  }
  return out.str();
}

LateByStall lateByStall(const TickLatencyReport& report, nanoseconds stall) {
  LateByStall r;
  for (const auto& [second, s] : report.seconds) {
    const bool stalled = s.longest_gap >= stall;
    ++r.seconds;
    r.late += s.late;
    if (!stalled) continue;
    ++r.stalled_seconds;
    r.late_in_stalled_seconds += s.late;
  }
  return r;
}

std::string runSecondsCsv(const TickLatencyReport& report,
                          const std::vector<std::pair<std::string, std::map<std::int64_t, double>>>& extra) {
  std::ostringstream out;
  out << "second,ticks,late,longest_gap_ms";
  for (const auto& [name, values] : extra) out << "," << name;
  out << "\n";
  char field[64];
  for (const auto& [second, s] : report.seconds) {
    std::snprintf(field, sizeof field, "%lld,%llu,%llu,%.3f", static_cast<long long>(second),
                  static_cast<unsigned long long>(s.ticks), static_cast<unsigned long long>(s.late),
                  milliseconds(s.longest_gap));
    out << field;
    for (const auto& [name, values] : extra) {
      out << ",";
      if (const auto v = values.find(second); v != values.end()) {
        std::snprintf(field, sizeof field, "%.3f", v->second);
        out << field;
      }
    }
    out << "\n";
  }
  return out.str();
}

std::string latencyHistogramSvg(const TickLatencyReport& report, const std::string& title) {
  const auto edges = latencyBinEdges();
  const std::size_t bins = edges.size() + 1;
  const double left = 70.0, top = 50.0, bottom = 70.0, legend = 80.0, bin_w = 56.0, plot_h = 300.0;
  const double plot_w = bin_w * double(bins);
  std::uint64_t most = 1;
  for (const AgentLatency& a : report.agents)
    for (std::size_t i = 0; i < bins; ++i) most = std::max(most, binCount(a.delays, edges, i));
  // Counts on a log scale, so that the rare slow commands of the tail show beside the bulk;
  // its floor is half a command, so that a bin of one command has a bar.
  const double decades = std::max(1.0, std::ceil(std::log10(double(most)) + 1e-9));
  const double floor = std::log10(0.5);
  auto y = [&](double count) {
    return top + plot_h * (1.0 - (std::log10(std::max(0.5, count)) - floor) / (decades - floor));
  };

  SvgWriter svg(left + plot_w + legend, top + plot_h + bottom);
  for (int d = 0; d <= int(decades); ++d) {
    const double v = std::pow(10.0, d);
    svg.line(left, y(v), left + plot_w, y(v), "stroke=\"#eeeeee\"");
    svg.text(left - 5.0, y(v) + 4.0, tickLabel(v, 1.0), "text-anchor=\"end\"");
  }
  const double bar_w = (bin_w - 8.0) / kLegCount;
  for (std::size_t i = 0; i < bins; ++i) {
    const double x0 = left + bin_w * double(i) + 4.0;
    for (LegId leg : kAllLegs) {
      const std::uint64_t n = binCount(report.agents[static_cast<std::size_t>(index(leg))].delays, edges, i);
      if (n == 0) continue;
      const double top_y = y(double(n));
      svg.rect(x0 + bar_w * index(leg), top_y, bar_w, top + plot_h - top_y,
               "fill=\"" + std::string(legColour(leg)) + "\"");
    }
    const double cx = left + bin_w * (double(i) + 0.5);
    svg.text(cx, top + plot_h + 14.0, binName(edges, i),
             "text-anchor=\"end\" font-size=\"10\" transform=\"rotate(-40 " + svgNumber(cx) + " " +
                 svgNumber(top + plot_h + 14.0) + ")\"");
  }
  if (report.period) {
    // The period of real time: commands right of it came after the next tick was due.
    for (std::size_t i = 0; i < edges.size(); ++i)
      if (edges[i] >= *report.period) {
        const double x = left + bin_w * double(i + 1);
        svg.line(x, top, x, top + plot_h, "stroke=\"#d62728\" stroke-dasharray=\"4,3\"");
        svg.text(x + 3.0, top + 12.0, "period " + tickLabel(milliseconds(*report.period), 0.01) + " ms",
                 "fill=\"#d62728\" font-size=\"10\"");
        break;
      }
  }
  svg.rect(left, top, plot_w, plot_h, "fill=\"none\" stroke=\"black\"");
  for (LegId leg : kAllLegs) {
    const double ly = top + 15.0 + 18.0 * index(leg);
    svg.rect(left + plot_w + 10.0, ly - 10.0, 12.0, 12.0, "fill=\"" + std::string(legColour(leg)) + "\"");
    svg.text(left + plot_w + 28.0, ly, std::string(name(leg)));
  }
  const AgentLatency all = report.allAgents();
  char subtitle[200];
  std::snprintf(subtitle, sizeof subtitle,
                "%llu ticks at %.0f/s; all agents: p50 %.3f, p99 %.3f, p99.9 %.3f, max %.3f ms; late %llu, missed %llu",
                static_cast<unsigned long long>(report.ticks), report.tickRate(), milliseconds(all.delays.percentile(0.5)),
                milliseconds(all.delays.percentile(0.99)), milliseconds(all.delays.percentile(0.999)),
                milliseconds(all.delays.max()), static_cast<unsigned long long>(all.late),
                static_cast<unsigned long long>(all.missed));
  svg.text(left, 20.0, title, "font-size=\"14\"");
  svg.text(left, 38.0, subtitle, "font-size=\"11\"");
  svg.text(15.0, top + plot_h / 2.0, "commands per bin",
           "text-anchor=\"middle\" transform=\"rotate(-90 15 " + svgNumber(top + plot_h / 2.0) + ")\"");
  svg.text(left + plot_w / 2.0, top + plot_h + bottom - 6.0, "delay from the tick's BODY_STATE to the agent's command",
           "text-anchor=\"middle\"");
  return svg.finish();
}

}  // namespace walknet::analysis
