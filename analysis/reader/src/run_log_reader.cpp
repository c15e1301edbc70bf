// The run log reader: LcmLogReader (lcm_log_file.hpp) splits the file into events, and
// every message passes walknet::decodeChecked before the analyser sees it.
#include "walknet/analysis/run_log_reader.hpp"

#include <filesystem>
#include <fstream>
#include <limits>
#include <unordered_map>

#include "walknet/analysis/message_conversion.hpp"
#include "walknet/message_bus/topics.hpp"
#include "walknet/message_bus/wire_check.hpp"

namespace walknet::analysis {
namespace {

template <class Msg>
bool decode(const LcmLogEvent& event, Msg& msg) {
  std::string why;
  return decodeChecked(event.data.data(), event.data.size(), msg, why);
}

std::string channelList(const std::map<std::string, std::uint64_t>& counts) {
  std::string out;
  for (const auto& [channel, n] : counts) out += (out.empty() ? "" : ", ") + channel + " (" + std::to_string(n) + ")";
  return out.empty() ? "none" : out;
}

// If some channel is <X>BODY_STATE, the prefix the user probably meant.
std::string prefixHint(const std::map<std::string, std::uint64_t>& counts) {
  const std::string body = "BODY_STATE";
  for (const auto& entry : counts) {
    const std::string& channel = entry.first;
    if (channel.size() >= body.size() && channel.compare(channel.size() - body.size(), body.size(), body) == 0)
      return "; try --prefix " + (channel.size() == body.size() ? std::string("\"\"") : channel.substr(0, channel.size() - body.size()));
  }
  return "";
}

}  // namespace

RunLog readRunLog(const std::string& path, const std::string& prefix, const ReadProgress& progress) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw RunLogError("cannot read the log " + path + ": no such file (give the file lcm-logger wrote)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RunLogError("cannot open the log " + path + " for reading (check its permissions)");
  return readRunLog(in, path, prefix, progress);
}

RunLog readRunLog(std::istream& in, const std::string& path, const std::string& prefix, const ReadProgress& progress) {
  Channels channels;
  try {
    channels = Channels(prefix);
  } catch (const std::invalid_argument& e) {
    throw RunLogError(std::string("bad --prefix: ") + e.what());
  }
  LcmLogReader log(in);

  RunLog result;
  RunRecordBuilder builder;
  std::int64_t last_body_tick = std::numeric_limits<std::int64_t>::min();

  // What to do with each channel the analyser understands.
  using Handler = std::function<void(const LcmLogEvent&)>;
  std::unordered_map<std::string, Handler> handlers;
  handlers[channels.bodyState().channel] = [&](const LcmLogEvent& e) {
    body_state_t msg;
    if (!decode(e, msg)) return void(++result.undecodable);
    builder.addBody(toBodySample(msg));
    last_body_tick = msg.tick;
  };
  handlers[channels.supervisorCommand().channel] = [&](const LcmLogEvent& e) {
    supervisor_command_t msg;
    if (!decode(e, msg)) return void(++result.undecodable);
    builder.addSupervisor(toSupervisorSample(msg, last_body_tick));
  };
  handlers[channels.fault().channel] = [&](const LcmLogEvent& e) {
    fault_t msg;
    if (!decode(e, msg)) return void(++result.undecodable);
    builder.addFault(msg.active);
  };
  for (LegId leg : kAllLegs) {
    handlers[channels.legSensor(leg).channel] = [&, leg](const LcmLogEvent& e) {
      leg_sensor_t msg;
      if (!decode(e, msg)) return void(++result.undecodable);
      if (msg.leg != index(leg)) return void(++result.mismatched);
      builder.addSensor(leg, toLegSensorSample(msg));
    };
    handlers[channels.legCommand(leg).channel] = [&, leg](const LcmLogEvent& e) {
      leg_command_t msg;
      if (!decode(e, msg)) return void(++result.undecodable);
      const auto sample = toLegCommandSample(msg);
      if (msg.leg != index(leg) || !sample) return void(++result.mismatched);
      builder.addCommand(leg, *sample);
    };
  }

  LcmLogEvent event;
  while (log.next(event)) {
    ++result.events;
    ++result.channel_counts[event.channel];
    const auto handler = handlers.find(event.channel);
    if (handler != handlers.end()) handler->second(event);
    if (progress && result.events % 4096 == 0 && !progress(result.events))
      throw RunLogError("stopped while reading " + path);
  }
  result.damage = log.damage();
  if (result.events == 0)
    throw RunLogError("the log " + path + " holds no LCM events: it is empty or not an LCM log (record one with lcm-logger)" +
                      (result.damage.any() ? " (" + describe(result.damage) + ")" : std::string()));
  result.record = std::move(builder).build();
  if (result.record.body.empty())
    throw RunLogError("no " + channels.bodyState().channel + " messages in " + path +
                      ": was the prefix right (--prefix \"" + prefix + "\")? channels seen: " +
                      channelList(result.channel_counts) + prefixHint(result.channel_counts));
  return result;
}

}  // namespace walknet::analysis
