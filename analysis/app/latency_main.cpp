// walknet_latency: listens to a robot's channels during a run and measures, per world tick,
// the time from the world's BODY_STATE of the tick to each leg agent's command for it
// (tick_latency.hpp); prints the table and writes it with an SVG histogram to --out.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <iostream>
#include <optional>

#include "walknet/analysis/message_conversion.hpp"
#include "walknet/analysis/output_file.hpp"
#include "walknet/analysis/tick_latency.hpp"
#include "walknet/clock.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/program/process_options.hpp"

namespace {

// The CPUs' time and the part of it the hypervisor took (steal), in jiffies, from the
// first line of /proc/stat; none where there is no such file or line.
std::optional<std::pair<std::uint64_t, std::uint64_t>> cpuTimeAndSteal() {
  std::ifstream stat("/proc/stat");
  std::string cpu;
  std::array<std::uint64_t, 8> t{};  // user nice system idle iowait irq softirq steal
  if (!(stat >> cpu) || cpu != "cpu") return std::nullopt;
  for (auto& v : t)
    if (!(stat >> v)) return std::nullopt;
  std::uint64_t total = 0;
  for (auto v : t) total += v;
  return std::make_pair(total, t[7]);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace walknet;
  using namespace walknet::analysis;

  BusOptions bus_options;
  double rate_hz = 0.0, duration_s = 0.0, idle_exit_s = 2.0;
  std::string out_dir, title;
  CLI::App app{
      "Measures, during a run, the time from the world publishing each tick (its BODY_STATE) to each leg agent's "
      "command for that tick arriving: p50/p99/p99.9/max per agent, a histogram, late commands (after the next tick "
      "was due, real time only) and missed ticks. Start it before the world; it stops when the world has been "
      "silent for --idle-exit s, after --duration s, or on Ctrl-C, and prints the table (docs/performance.md)."};
  addBusOptions(app, bus_options);
  app.add_option("--rate", rate_hz,
                 "the world's real-time tick rate (its --rate) [Hz]; default: its step (utime per tick), the rate a "
                 "real-time world runs at unless told another")
      ->check(CLI::Range(0.0, 100000.0));
  app.add_option("--duration", duration_s, "wall seconds to listen; 0: until the world falls silent or Ctrl-C")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--idle-exit", idle_exit_s,
                 "stop once no BODY_STATE came for this many wall seconds after the first; 0: never")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--out", out_dir,
                 "directory for latency.txt, latency.svg and latency_seconds.csv (the run second by second: ticks, "
                 "late commands, the world's longest wait between two ticks, the hypervisor's steal %; created if "
                 "missing); default: none");
  app.add_option("--title", title, "first line of the report and the picture; default: the prefix and URL");
  CLI11_PARSE(app, argc, argv);
  setUpLogging("walknet_latency", bus_options.log_level);

  try {
    const Channels channels(bus_options.prefix);
    LcmBus bus(bus_options.lcm_url);
    applyKey(bus, bus_options);
    // Delays between the kernel's arrival stamps of two datagrams: what the world's own
    // socket saw, however late this process wakes to read them.
    bus.stampArrivals();
    auto received = [&] { return bus.arrivalTime().value_or(EventTime(wallClockUtime() * 1000)); };
    const SteadyClock clock;
    const TimePoint started = clock.now();

    TickLatencyRecorder recorder;
    std::optional<body_state_t> previous_body;
    std::optional<TimePoint> last_body;
    std::vector<Subscription> subscriptions;
    subscriptions.push_back(bus.subscribe<body_state_t>(channels.bodyState(), [&](const body_state_t& msg) {
      const EventTime at = received();
      std::string why;
      const auto event = toTickEvent(msg, previous_body, rate_hz, why);
      if (!event) return bus.drops().drop(channels.bodyState().channel, why);
      recorder.tickPublished(event->tick, at, event->period);
      previous_body = msg;
      last_body = clock.now();
    }));
    for (LegId leg : kAllLegs)
      subscriptions.push_back(
          bus.subscribe<leg_command_t>(channels.legCommand(leg), [&, leg](const leg_command_t& msg) {
            const EventTime at = received();
            std::string why;
            const auto tick = toCommandTick(leg, msg, why);
            if (!tick) return bus.drops().drop(channels.legCommand(leg).channel, why);
            recorder.commandArrived(leg, *tick, at);
          }));

    const std::string where = bus_options.lcm_url.empty() ? "the LCM default URL" : bus_options.lcm_url;
    if (title.empty()) title = "walknet tick latency, prefix '" + bus_options.prefix + "' on " + where;
    installStopHandlers();
    spdlog::info("listening on {} for {} and LEG_COMMAND_*", where, channels.bodyState().channel);
    // Steal per Unix second, beside the ticks' seconds (their kernel stamps are Unix time).
    std::map<std::int64_t, double> steal_percent;
    std::optional<std::pair<std::int64_t, std::pair<std::uint64_t, std::uint64_t>>> steal_mark;
    for (;;) {
      if (stopRequested()) break;
      const std::int64_t second = wallClockUtime() / 1000000;
      if (!steal_mark || second != steal_mark->first) {
        if (const auto cpu = cpuTimeAndSteal()) {
          if (steal_mark && cpu->first > steal_mark->second.first && second == steal_mark->first + 1)
            steal_percent[steal_mark->first] = 100.0 * double(cpu->second - steal_mark->second.second) /
                                               double(cpu->first - steal_mark->second.first);
          steal_mark = std::make_pair(second, *cpu);
        }
      }
      const TimePoint now = clock.now();
      if (duration_s > 0 && now - started >= fromSeconds(duration_s)) break;
      if (idle_exit_s > 0 && last_body && now - *last_body >= fromSeconds(idle_exit_s)) break;
      bus.handle(std::chrono::milliseconds(20));
    }

    const TickLatencyReport report = recorder.report();
    std::string text = latencyReportText(report, title);
    text += "messages dropped (malformed, not authentic or inconsistent): " + std::to_string(bus.drops().total()) + "\n";
    std::cout << text << std::flush;
    if (!out_dir.empty()) {
      std::filesystem::create_directories(out_dir);
      writeOutputFile(std::filesystem::path(out_dir) / "latency.txt", text);
      writeOutputFile(std::filesystem::path(out_dir) / "latency.svg", latencyHistogramSvg(report, title));
      writeOutputFile(std::filesystem::path(out_dir) / "latency_seconds.csv",
                      runSecondsCsv(report, {{"steal_percent", steal_percent}}));
    }
    if (report.ticks == 0) {
      spdlog::error("no tick seen on {} at {}: is the world running, with this --prefix, --lcm-url and --key-file?",
                    channels.bodyState().channel, where);
      return 1;
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
