#pragma once
// Reads one run's LCM log (as written by lcm-logger) into a RunRecord. This header does
// not include LCM; run_log_reader.cpp is the one file of the analyser that does (a log
// file is not the bus, so it does not go through MessageBus).

#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>

#include "walknet/analysis/run_record.hpp"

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
  std::uint64_t undecodable = 0;  // messages of a known channel that did not decode as its type
  std::uint64_t mismatched = 0;   // e.g. a leg_sensor_t with leg = R2 on LEG_SENSOR_L1
};

// Called every few thousand events with the number read so far; returning false stops
// the reading (RunLogError "stopped").
using ReadProgress = std::function<bool(std::uint64_t events_read)>;

// `prefix` is the channel prefix the run used (--prefix of its programs). Throws
// RunLogError with what is wrong and what to do for a missing or empty log, and for a log
// without BODY_STATE on that prefix (naming the channels it does hold).
RunLog readRunLog(const std::string& path, const std::string& prefix, const ReadProgress& progress = {});

}  // namespace walknet::analysis
