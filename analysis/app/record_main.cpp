// walknet_record: records every message of a run to an LCM log file, like lcm-logger, but
// with a deep receive queue and walknet's checked udpm receiver. lcm-logger subscribes with LCM's default queue of 30 messages
// and silently loses ticks when a lockstep world outruns it on a busy machine; a log that
// misses ticks gives a different summary for the same run.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <csignal>
#include <iostream>

#include "walknet/clock.hpp"
#include "walknet/message_bus/lcm_bus.hpp"
#include "walknet/program/process_options.hpp"
#include "walknet/program/realtime.hpp"

int main(int argc, char** argv) {
  std::string url, file, channel = ".*";
  CLI::App app{"Record every LCM message to a log file (readable by walknet_analyse, lcm-logplayer, lcm-spy)."};
  app.add_option("file", file, "log file to write (overwritten)")->required();
  app.add_option("--lcm-url", url, "LCM URL; default: $LCM_DEFAULT_URL or LCM's default");
  app.add_option("--channel", channel, "channels to record (regular expression)")->capture_default_str();
  // A lockstep run of SCHED_FIFO programs leaves a normal process almost no CPU: its receive
  // queue overflows and the log loses ticks. The recorder keeps up when it runs as they do.
  walknet::RealtimeOptions realtime_options;
  walknet::addRealtimeOptions(app, realtime_options);
  CLI11_PARSE(app, argc, argv);
  const walknet::RealtimeResult realtime = walknet::applyRealtime(realtime_options);
  if (!realtime.applied) std::cerr << "walknet_record: " << realtime.warning << "; running on without it\n";

  lcm::LogFile log(file, "w");
  if (!log.good()) {
    std::cerr << "walknet_record: cannot write " << file << "\n";
    return 1;
  }
  int64_t events = 0;
  try {
    // Through walknet's bus, so udpm datagrams are checked before anything reads them; the
    // messages are written as they came, authentication trailers included.
    walknet::LcmBus bus(url);
    const walknet::SubscriptionId id =
        bus.subscribeRaw(channel, [&](const std::string& ch, const void* data, std::size_t size) {
          lcm::LogEvent event{};
          event.timestamp = walknet::wallClockUtime();
          event.channel = ch;
          event.datalen = static_cast<int32_t>(size);
          event.data = const_cast<void*>(data);
          log.writeEvent(&event);
          ++events;
        });
    walknet::installStopHandlers();
    while (!walknet::stopRequested()) bus.handle(std::chrono::milliseconds(100));
    // What the kernel still holds for us was sent before the stop: write it too.
    while (bus.handle(std::chrono::milliseconds(0)) > 0) {
    }
    bus.unsubscribe(id);
  } catch (const std::exception& e) {
    std::cerr << "walknet_record: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "walknet_record: " << events << " messages written to " << file << "\n";
  return 0;
}
