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

struct Payload {
  const std::uint8_t* data;
  std::size_t size;
};

// The payload of an event: signed with the run's key when there is one, its trailer
// stripped when there is none.
std::optional<std::size_t> payloadSize(const LcmLogEvent& event, const MessageAuthenticator* key) {
  std::string why;
  if (key) return key->authentic(event.channel, event.data.data(), event.data.size(), why);
  return sizeWithoutTrailer(event.data.data(), event.data.size());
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

RunLog readRunLog(const std::string& path, const std::string& prefix, const ReadProgress& progress,
                  const std::optional<AuthKey>& key) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw RunLogError("cannot read the log " + path + ": no such file (give the file lcm-logger wrote)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RunLogError("cannot open the log " + path + " for reading (check its permissions)");
  return readRunLog(in, path, prefix, progress, key);
}

RunLog readRunLog(std::istream& in, const std::string& path, const std::string& prefix, const ReadProgress& progress,
                  const std::optional<AuthKey>& key) {
  Channels channels;
  try {
    channels = Channels(prefix);
  } catch (const std::invalid_argument& e) {
    throw RunLogError(std::string("bad --prefix: ") + e.what());
  }
  LcmLogReader log(in);

  RunLog result;
  RunRecordBuilder builder;
  const std::optional<MessageAuthenticator> authenticator =
      key ? std::optional<MessageAuthenticator>(std::in_place, *key) : std::nullopt;
  // A handler gets the authenticated payload, which it decodes through decodeChecked.
  const auto decode = [](const Payload& p, auto& msg) {
    std::string why;
    return decodeChecked(p.data, p.size, msg, why);
  };
  std::int64_t last_body_tick = std::numeric_limits<std::int64_t>::min();

  // What to do with each channel the analyser understands.
  using Handler = std::function<void(const Payload&)>;
  std::unordered_map<std::string, Handler> handlers;
  handlers[channels.bodyState().channel] = [&](const Payload& e) {
    body_state_t msg;
    if (!decode(e, msg)) return void(++result.undecodable);
    builder.addBody(toBodySample(msg));
    last_body_tick = msg.tick;
  };
  handlers[channels.supervisorCommand().channel] = [&](const Payload& e) {
    supervisor_command_t msg;
    if (!decode(e, msg)) return void(++result.undecodable);
    builder.addSupervisor(toSupervisorSample(msg, last_body_tick));
  };
  handlers[channels.fault().channel] = [&](const Payload& e) {
    fault_t msg;
    if (!decode(e, msg)) return void(++result.undecodable);
    builder.addFault(msg.active);
  };
  for (LegId leg : kAllLegs) {
    handlers[channels.legSensor(leg).channel] = [&, leg](const Payload& e) {
      leg_sensor_t msg;
      if (!decode(e, msg)) return void(++result.undecodable);
      if (msg.leg != index(leg)) return void(++result.mismatched);
      builder.addSensor(leg, toLegSensorSample(msg));
    };
    handlers[channels.legCommand(leg).channel] = [&, leg](const Payload& e) {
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
    if (progress && result.events % 4096 == 0 && !progress(result.events))
      throw RunLogError("stopped while reading " + path);
    const auto handler = handlers.find(event.channel);
    if (handler == handlers.end()) continue;
    if (const auto size = payloadSize(event, authenticator ? &*authenticator : nullptr))
      handler->second(Payload{event.data.data(), *size});
    else
      ++result.unauthentic;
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
