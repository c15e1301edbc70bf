#pragma once
// Reads one run's LCM log (as written by lcm-logger) into a RunRecord. Neither this
// reader nor its log-format reader (lcm_log_file.hpp) uses the LCM library: every byte of
// the file is hostile, a damaged log is read as far as it can be, and every message
// passes walknet::decodeChecked (wire_check.hpp) before it is used.

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "walknet/analysis/lcm_log_file.hpp"

#include "walknet/analysis/run_record.hpp"
#include "walknet/message_bus/message_auth.hpp"

namespace walknet::analysis {

// A log that cannot be analysed: missing, empty, or without the channels needed.
class RunLogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunLog {
  RunRecord record;
  std::map<std::string, std::uint64_t> channel_counts;  // every channel in the log, with its message count
  std::uint64_t events = 0;
  std::uint64_t undecodable = 0;  // messages of a known channel that did not pass decodeChecked as its type
  std::uint64_t mismatched = 0;   // e.g. a leg_sensor_t with leg = R2 on LEG_SENSOR_L1
  std::uint64_t unauthentic = 0;  // with a key: messages of a known channel not signed with it
  LcmLogDamage damage;            // garbage, rejected events, a cut-off tail (describe(damage) says it)
};

// Called every few thousand events with the number read so far; returning false stops
// the reading (RunLogError "stopped").
using ReadProgress = std::function<bool(std::uint64_t events_read)>;

// `prefix` is the channel prefix the run used (--prefix of its programs). With `key` (the
// run's message key), only messages signed with it are read — a log records whatever
// reached the recorder, a forger's messages included; the signatures of a recorded run
// are old and may repeat, so only the MAC is checked (MessageAuthenticator::authentic).
// Without, signatures are ignored. Throws RunLogError with what is wrong and what to do
// for a missing or empty log, and for a log without BODY_STATE on that prefix (naming
// the channels it does hold).
RunLog readRunLog(const std::string& path, const std::string& prefix, const ReadProgress& progress = {},
                  const std::optional<AuthKey>& key = std::nullopt);
// The same from a stream (`name` stands for the file in errors), e.g. a log in memory.
RunLog readRunLog(std::istream& in, const std::string& name, const std::string& prefix,
                  const ReadProgress& progress = {}, const std::optional<AuthKey>& key = std::nullopt);

}  // namespace walknet::analysis
