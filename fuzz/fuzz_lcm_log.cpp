// The LCM log reader of walknet_analyse on arbitrary bytes: LcmLogReader must account for
// every byte (in an accepted event or counted as skipped), keep to its limits, and
// readRunLog must end in a RunLog or a RunLogError, never a crash. Every message of the
// walknet channels goes through decodeChecked.
#include <cstddef>
#include <cstdint>
#include <sstream>

#include "fuzz_check.hpp"
#include "walknet/analysis/lcm_log_file.hpp"
#include "walknet/analysis/run_log_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walknet;
  using namespace walknet::analysis;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  {
    std::istringstream in(bytes);
    const LcmLogLimits limits{63, 4096};
    LcmLogReader reader(in, limits);
    LcmLogEvent e;
    std::uint64_t in_events = 0, n = 0;
    while (reader.next(e)) {
      fuzz::check(!e.channel.empty() && e.channel.size() <= limits.max_channel_bytes, "channel length");
      fuzz::check(e.data.size() <= limits.max_data_bytes, "data length");
      in_events += kLcmLogHeaderBytes + e.channel.size() + e.data.size();
      ++n;
    }
    fuzz::check(n == reader.events(), "events counted");
    fuzz::check(in_events + reader.damage().skipped_bytes == size,
                "every byte in an event or skipped: " + std::to_string(in_events) + " + " +
                    std::to_string(reader.damage().skipped_bytes) + " != " + std::to_string(size));
  }
  try {
    std::istringstream in(bytes);
    const RunLog log = readRunLog(in, "fuzz.lcmlog", "");
    fuzz::check(log.events > 0 && !log.record.body.empty(), "a RunLog has events and body states");
  } catch (const RunLogError& e) {
    fuzz::check(std::string(e.what()).find("fuzz.lcmlog") != std::string::npos, "the error names the log");
  }
  return 0;
}
