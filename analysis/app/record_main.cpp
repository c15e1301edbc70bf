// walknet_record: records every message of a run to an LCM log file, like lcm-logger, but
// with a deep receive queue. lcm-logger subscribes with LCM's default queue of 30 messages
// and silently loses ticks when a lockstep world outruns it on a busy machine; a log that
// misses ticks gives a different summary for the same run.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <csignal>
#include <iostream>

#include "walknet/message_bus/process_options.hpp"

int main(int argc, char** argv) {
  std::string url, file, channel = ".*";
  CLI::App app{"Record every LCM message to a log file (readable by walknet_analyse, lcm-logplayer, lcm-spy)."};
  app.add_option("file", file, "log file to write (overwritten)")->required();
  app.add_option("--lcm-url", url, "LCM URL; default: $LCM_DEFAULT_URL or LCM's default");
  app.add_option("--channel", channel, "channels to record (regular expression)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::cerr << "walknet_record: cannot open LCM URL '" << url << "'\n";
    return 1;
  }
  lcm::LogFile log(file, "w");
  if (!log.good()) {
    std::cerr << "walknet_record: cannot write " << file << "\n";
    return 1;
  }
  int64_t events = 0;
  auto* subscription = lcm.subscribeFunction<lcm::LogFile*>(
      channel,
      [](const lcm::ReceiveBuffer* rbuf, const std::string& ch, lcm::LogFile* out) {
        lcm::LogEvent event{};
        event.timestamp = rbuf->recv_utime;
        event.channel = ch;
        event.datalen = static_cast<int32_t>(rbuf->data_size);
        event.data = rbuf->data;
        out->writeEvent(&event);
      },
      &log);
  subscription->setQueueCapacity(1000000);
  walknet::installStopHandlers();
  while (!walknet::stopRequested())
    if (lcm.handleTimeout(100) > 0) ++events;
  std::cerr << "walknet_record: " << events << " messages written to " << file << "\n";
  return 0;
}
