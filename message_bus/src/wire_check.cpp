#include "walknet/message_bus/wire_check.hpp"

#include <cmath>
#include <cstring>

#include "walknet/body_state_t.hpp"
#include "walknet/emergency_stop_t.hpp"
#include "walknet/fault_t.hpp"
#include "walknet/leg_command_t.hpp"
#include "walknet/leg_coordination_t.hpp"
#include "walknet/leg_sensor_t.hpp"
#include "walknet/lifecycle_command_t.hpp"
#include "walknet/process_status_t.hpp"
#include "walknet/supervisor_command_t.hpp"

namespace walknet {
namespace {

using T = WireType;

// The fields of lcmtypes/*.lcm, in their order. wire_check_test.cpp checks each against
// the fingerprint lcm-gen computed from the .lcm file.
const Schema kBodyState{"body_state_t",
                        {{"utime", T::Int64, 1},
                         {"tick", T::Int64, 1},
                         {"position", T::Double, 3},
                         {"orientation", T::Double, 3},
                         {"forward_speed", T::Double, 1},
                         {"yaw_rate", T::Double, 1},
                         {"height", T::Double, 1},
                         {"legs_in_stance", T::Int8, 1},
                         {"supported", T::Boolean, 1},
                         {"fallen", T::Boolean, 1},
                         {"stability_margin", T::Double, 1},
                         {"slip", T::Double, 1},
                         {"lockstep", T::Boolean, 1}}};
const Schema kEmergencyStop{"emergency_stop_t",
                            {{"utime", T::Int64, 1},
                             {"source", T::String, 1},
                             {"engaged", T::Boolean, 1},
                             {"reason", T::String, 1}}};
const Schema kFault{"fault_t",
                    {{"utime", T::Int64, 1},
                     {"source", T::String, 1},
                     {"leg", T::Int8, 1},
                     {"joint", T::Int8, 1},
                     {"code", T::Int16, 1},
                     {"severity", T::Int8, 1},
                     {"active", T::Boolean, 1},
                     {"reason", T::String, 1}}};
const Schema kLegCommand{"leg_command_t",
                         {{"utime", T::Int64, 1},
                          {"tick", T::Int64, 1},
                          {"leg", T::Int8, 1},
                          {"velocity", T::Double, 3},
                          {"state", T::Int8, 1}}};
const Schema kLegCoordination{"leg_coordination_t",
                              {{"utime", T::Int64, 1},
                               {"tick", T::Int64, 1},
                               {"leg", T::Int8, 1},
                               {"state", T::Int8, 1},
                               {"seconds_in_state", T::Double, 1},
                               {"step_position", T::Double, 1},
                               {"foot_x", T::Double, 1},
                               {"pep_shift", T::Double, 1},
                               {"touch_down", T::Boolean, 1},
                               {"lift_off", T::Boolean, 1},
                               {"ground_contact", T::Boolean, 1},
                               {"hold_distance", T::Int8, 1},
                               {"angle", T::Double, 3},
                               {"foot", T::Double, 3},
                               {"heartbeat", T::Int64, 1}}};
const Schema kLegSensor{"leg_sensor_t",
                        {{"utime", T::Int64, 1},
                         {"tick", T::Int64, 1},
                         {"leg", T::Int8, 1},
                         {"angle", T::Double, 3},
                         {"velocity", T::Double, 3},
                         {"torque", T::Double, 3},
                         {"load", T::Double, 1},
                         {"ground_contact", T::Boolean, 1},
                         {"obstacle", T::Double, 4}}};
const Schema kLifecycleCommand{"lifecycle_command_t",
                               {{"utime", T::Int64, 1},
                                {"target", T::String, 1},
                                {"transition", T::Int8, 1},
                                {"reason", T::String, 1}}};
const Schema kProcessStatus{"process_status_t",
                            {{"utime", T::Int64, 1},
                             {"source", T::String, 1},
                             {"state", T::Int8, 1},
                             {"tick", T::Int64, 1},
                             {"rate_hz", T::Double, 1},
                             {"messages_received", T::Int64, 1},
                             {"messages_dropped", T::Int64, 1},
                             {"controller_state", T::Int8, 1},
                             {"detail", T::String, 1}}};
const Schema kSupervisorCommand{"supervisor_command_t",
                                {{"utime", T::Int64, 1},
                                 {"seq", T::Int64, 1},
                                 {"tick", T::Int64, 1},
                                 {"walking_on", T::Boolean, 1},
                                 {"v_ref", T::Double, 1},
                                 {"yaw_rate_ref", T::Double, 1}}};

const char* lcmTypeName(WireType t) {
  switch (t) {
    case T::Int8: return "int8_t";
    case T::Int16: return "int16_t";
    case T::Int32: return "int32_t";
    case T::Int64: return "int64_t";
    case T::Double: return "double";
    case T::Boolean: return "boolean";
    case T::String: return "string";
  }
  return "";
}

std::size_t fixedBytes(WireType t) {
  switch (t) {
    case T::Int8:
    case T::Boolean: return 1;
    case T::Int16: return 2;
    case T::Int32: return 4;
    case T::Int64:
    case T::Double: return 8;
    case T::String: return 0;
  }
  return 0;
}

// lcmgen.c's hash_update and hash_string_update, on signed 64-bit values as there.
std::int64_t hashUpdate(std::int64_t v, char c) {
  const auto u = static_cast<std::uint64_t>(v);
  const auto mixed = (u << 8) ^ static_cast<std::uint64_t>(v >> 55);
  return static_cast<std::int64_t>(mixed + static_cast<std::uint64_t>(static_cast<std::int64_t>(c)));
}
std::int64_t hashString(std::int64_t v, const std::string& s) {
  v = hashUpdate(v, static_cast<char>(s.size()));
  for (char c : s) v = hashUpdate(v, c);
  return v;
}

std::uint64_t bigEndian(const unsigned char* p, std::size_t n) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < n; ++i) v = (v << 8) | p[i];
  return v;
}

}  // namespace

template <> const Schema& schemaOf<body_state_t>() { return kBodyState; }
template <> const Schema& schemaOf<emergency_stop_t>() { return kEmergencyStop; }
template <> const Schema& schemaOf<fault_t>() { return kFault; }
template <> const Schema& schemaOf<leg_command_t>() { return kLegCommand; }
template <> const Schema& schemaOf<leg_coordination_t>() { return kLegCoordination; }
template <> const Schema& schemaOf<leg_sensor_t>() { return kLegSensor; }
template <> const Schema& schemaOf<lifecycle_command_t>() { return kLifecycleCommand; }
template <> const Schema& schemaOf<process_status_t>() { return kProcessStatus; }
template <> const Schema& schemaOf<supervisor_command_t>() { return kSupervisorCommand; }

std::int64_t fingerprint(const Schema& schema) {
  std::int64_t v = 0x12345678;
  for (const WireField& f : schema.fields) {
    v = hashString(v, f.name);
    v = hashString(v, lcmTypeName(f.type));  // every walknet field is of a primitive type
    if (f.count == 1) {
      v = hashUpdate(v, 0);  // no dimensions
    } else {
      v = hashUpdate(v, 1);  // one dimension,
      v = hashUpdate(v, 0);  // of constant size (LCM_CONST),
      v = hashString(v, std::to_string(f.count));
    }
  }
  const auto u = static_cast<std::uint64_t>(v);
  return static_cast<std::int64_t>((u << 1) + ((u >> 63) & 1));
}

std::string checkWire(const Schema& schema, std::int64_t hash, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  if (size > kMaxPayloadBytes) return std::to_string(size) + " bytes, more than any walknet message";
  if (size < 8) return "shorter than a type fingerprint";
  if (static_cast<std::int64_t>(bigEndian(bytes, 8)) != hash)
    return std::string("type fingerprint is not that of ") + schema.type_name;
  std::size_t pos = 8;
  for (const WireField& f : schema.fields) {
    for (int i = 0; i < f.count; ++i) {
      if (f.type == T::String) {
        if (size - pos < 4) return std::string("truncated at ") + f.name;
        const auto length = static_cast<std::int32_t>(bigEndian(bytes + pos, 4));
        pos += 4;
        if (length < 1 || static_cast<std::size_t>(length) > kMaxStringBytes + 1)
          return std::string("string ") + f.name + " has length " + std::to_string(length);
        if (size - pos < static_cast<std::size_t>(length)) return std::string("truncated in ") + f.name;
        const auto* text = bytes + pos;
        if (text[length - 1] != 0 || std::memchr(text, 0, static_cast<std::size_t>(length - 1)) != nullptr)
          return std::string("string ") + f.name + " is not one NUL-terminated string";
        pos += static_cast<std::size_t>(length);
        continue;
      }
      const std::size_t n = fixedBytes(f.type);
      if (size - pos < n) return std::string("truncated at ") + f.name;
      if (f.type == T::Boolean && bytes[pos] > 1)
        return std::string("boolean ") + f.name + " is " + std::to_string(bytes[pos]);
      if (f.type == T::Double) {
        const std::uint64_t raw = bigEndian(bytes + pos, 8);
        double value;
        std::memcpy(&value, &raw, sizeof value);
        if (!std::isfinite(value)) return std::string(f.name) + " is not a finite number";
      }
      pos += n;
    }
  }
  if (pos != size) return std::to_string(size - pos) + " bytes after the last field";
  return "";
}

}  // namespace walknet
