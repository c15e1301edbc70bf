#include <algorithm>
#include <cstdio>
#include <string>

#include "walknet/actuator/can_bus.hpp"

namespace walknet {

namespace can_error {
std::string describe(std::uint32_t error_class) {
  static constexpr std::pair<std::uint32_t, const char*> kNames[] = {
      {kTxTimeout, "transmit timeout"}, {kLostArbitration, "lost arbitration"},
      {kController, "controller problem"}, {kProtocol, "protocol violation"},
      {kTransceiver, "transceiver problem"}, {kNoAck, "no acknowledgement (no other node on the bus?)"},
      {kBusOff, "bus off"}, {kBusError, "bus error"}, {kRestarted, "controller restarted"}};
  std::string out;
  for (const auto& [bit, text] : kNames)
    if (error_class & bit) out += (out.empty() ? "" : ", ") + std::string(text);
  if (out.empty()) out = "unclassified error frame";
  return out;
}
}  // namespace can_error

bool operator==(const CanFrame& a, const CanFrame& b) {
  if (a.id != b.id || a.extended != b.extended || a.rtr != b.rtr || a.error != b.error || a.length != b.length)
    return false;
  if (a.error && a.error_class != b.error_class) return false;
  const int n = std::min<int>(a.length, static_cast<int>(a.data.size()));  // a hostile length reads no further
  for (int i = 0; i < n; ++i)
    if (a.data[static_cast<std::size_t>(i)] != b.data[static_cast<std::size_t>(i)]) return false;
  return true;
}

std::string toString(const CanFrame& frame) {
  char buffer[64];
  if (frame.error) {
    std::snprintf(buffer, sizeof buffer, "ERR#%03X", static_cast<unsigned>(frame.error_class));
    return buffer;
  }
  std::snprintf(buffer, sizeof buffer, frame.extended ? "%08X#" : "%03X#", static_cast<unsigned>(frame.id));
  std::string out = buffer;
  if (frame.rtr) return out + "R";
  const int n = std::min<int>(frame.length, static_cast<int>(frame.data.size()));
  for (int i = 0; i < n; ++i) {
    std::snprintf(buffer, sizeof buffer, "%02X", frame.data[static_cast<std::size_t>(i)]);
    out += buffer;
  }
  if (frame.length > frame.data.size()) out += " (length " + std::to_string(frame.length) + ")";
  return out;
}

}  // namespace walknet
