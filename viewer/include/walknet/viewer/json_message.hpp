#pragma once
// walknet's messages as JSON, for the Foxglove WebSocket protocol and MCAP: a JSON Schema
// of each type and a checked payload as a JSON object. Both come from the wire schemas of
// message_bus (wire_check.hpp), which tests hold to lcm-gen's fingerprints of the .lcm
// files: a field added to a .lcm file and its schema shows here without another list.

#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "walknet/message_bus/wire_check.hpp"

namespace walknet::viewer {

// The JSON Schema (draft 2020-12) of `schema`'s messages as payloadToJson writes them:
// every field required, fixed arrays with their length, int64 as an integer.
nlohmann::json jsonSchemaOf(const Schema& schema);

// The fields of a payload that passed checkWire(schema, ...) as a JSON object; throws
// std::invalid_argument if it does not fit the schema (the caller checked it, so never).
nlohmann::json payloadToJson(const Schema& schema, const std::uint8_t* data, std::size_t size);

// "walknet.body_state_t": the schema name advertised for a type.
std::string schemaName(const Schema& schema);

}  // namespace walknet::viewer
