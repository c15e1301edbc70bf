#pragma once
// The one check every received walknet message passes before lcm-gen's decoder sees it.
//
// LCM 1.3.1's generated C++ decoders trust the bytes: a string length of 0 or below throws
// std::length_error out of decode(), and they accept trailing bytes, booleans other than
// 0/1 and NaN. checkWire() walks a payload against its type's wire layout (a Schema, one
// per .lcm file, whose LCM fingerprint is computed from the schema itself and must equal
// the one lcm-gen put in the type: a schema that drifts from its .lcm file does not pass
// tests/message_bus/wire_check_test.cpp) and accepts it only when
//   - it starts with the type's fingerprint,
//   - every string has a length of 1..kMaxStringBytes+1 within the buffer, ends in its NUL
//     and holds no other NUL,
//   - every boolean is 0 or 1 and every double is finite,
//   - the fields end exactly at the end of the payload.
// decodeChecked() is checkWire() then decode() (which cannot throw on a checked payload);
// MessageBus::subscribe and the log reader use it. What a receiver needs beyond the
// wire (leg ids, states, ranges) its converter checks.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace walknet {

// Longer strings than this (process names, one-line reasons) are hostile.
constexpr std::size_t kMaxStringBytes = 255;
// No walknet message is longer: a larger payload is dropped before any parsing.
constexpr std::size_t kMaxPayloadBytes = 1024;

enum class WireType { Int8, Int16, Int32, Int64, Double, Boolean, String };

struct WireField {
  const char* name;
  WireType type;
  int count;  // 1 for a scalar, N for a fixed array type name[N]
};

struct Schema {
  const char* type_name;
  std::vector<WireField> fields;
};

// The schema of each lcm-gen type of lcmtypes/, specialised in wire_check.cpp.
template <class Msg>
const Schema& schemaOf();

// The fingerprint lcm-gen derives from these fields (lcmgen.c: lcm_struct_hash, then the
// one-bit rotation of _computeHash).
std::int64_t fingerprint(const Schema& schema);

// Empty when `data` is a well-formed payload of `schema` carrying `hash`; otherwise what
// is wrong, in one line.
std::string checkWire(const Schema& schema, std::int64_t hash, const void* data, std::size_t size);

// A message as lcm-gen encodes it: the payload of an LCM datagram, before any signature.
template <class Msg>
std::vector<std::uint8_t> encodePayload(const Msg& msg) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(msg.getEncodedSize()));
  msg.encode(out.data(), 0, static_cast<int>(out.size()));
  return out;
}

template <class Msg>
bool decodeChecked(const void* data, std::size_t size, Msg& msg, std::string& why) {
  why = checkWire(schemaOf<Msg>(), Msg::getHash(), data, size);
  if (!why.empty()) return false;
  if (msg.decode(data, 0, static_cast<int>(size)) != static_cast<int>(size)) {
    why = "lcm-gen's decoder disagrees with the schema of " + std::string(Msg::getTypeName());
    return false;
  }
  return true;
}

}  // namespace walknet
