#include "walknet/viewer/json_message.hpp"

#include <cstring>
#include <stdexcept>

namespace walknet::viewer {
namespace {

nlohmann::json scalarSchema(WireType type) {
  switch (type) {
    case WireType::Int8: return {{"type", "integer"}, {"minimum", -128}, {"maximum", 127}};
    case WireType::Int16: return {{"type", "integer"}, {"minimum", -32768}, {"maximum", 32767}};
    case WireType::Int32: return {{"type", "integer"}};
    case WireType::Int64: return {{"type", "integer"}};
    case WireType::Double: return {{"type", "number"}};
    case WireType::Boolean: return {{"type", "boolean"}};
    case WireType::String: return {{"type", "string"}, {"maxLength", kMaxStringBytes}};
  }
  return {};
}

// Reads the big-endian fields of an LCM payload in order.
class PayloadCursor {
 public:
  PayloadCursor(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  nlohmann::json read(WireType type) {
    switch (type) {
      case WireType::Int8: return static_cast<std::int8_t>(unsigned_(1));
      case WireType::Int16: return static_cast<std::int16_t>(unsigned_(2));
      case WireType::Int32: return static_cast<std::int32_t>(unsigned_(4));
      case WireType::Int64: return static_cast<std::int64_t>(unsigned_(8));
      case WireType::Boolean: return unsigned_(1) != 0;
      case WireType::Double: {
        const std::uint64_t bits = unsigned_(8);
        double d;
        std::memcpy(&d, &bits, sizeof d);
        return d;
      }
      case WireType::String: {
        const auto length = static_cast<std::int32_t>(unsigned_(4));  // with its NUL
        if (length < 1) throw std::invalid_argument("string length below 1");
        need(static_cast<std::size_t>(length));
        std::string s(reinterpret_cast<const char*>(data_ + at_), static_cast<std::size_t>(length) - 1);
        at_ += static_cast<std::size_t>(length);
        return s;
      }
    }
    throw std::invalid_argument("unknown wire type");
  }
  std::uint64_t unsigned_(std::size_t bytes) {
    need(bytes);
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < bytes; ++i) v = (v << 8) | data_[at_ + i];
    at_ += bytes;
    return v;
  }
  bool atEnd() const { return at_ == size_; }

 private:
  void need(std::size_t bytes) const {
    if (size_ - at_ < bytes) throw std::invalid_argument("payload ends inside a field");
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace

std::string schemaName(const Schema& schema) { return std::string("walknet.") + schema.type_name; }

nlohmann::json jsonSchemaOf(const Schema& schema) {
  nlohmann::json properties = nlohmann::json::object();
  nlohmann::json required = nlohmann::json::array();
  for (const WireField& field : schema.fields) {
    nlohmann::json s = scalarSchema(field.type);
    if (field.count > 1)
      s = {{"type", "array"}, {"items", s}, {"minItems", field.count}, {"maxItems", field.count}};
    properties[field.name] = s;
    required.push_back(field.name);
  }
  return {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
          {"title", schemaName(schema)},
          {"type", "object"},
          {"properties", properties},
          {"required", required},
          {"additionalProperties", false}};
}

nlohmann::json payloadToJson(const Schema& schema, const std::uint8_t* data, std::size_t size) {
  PayloadCursor cursor(data, size);
  cursor.unsigned_(8);  // the fingerprint, which checkWire compared
  nlohmann::json out = nlohmann::json::object();
  for (const WireField& field : schema.fields) {
    if (field.count == 1) {
      out[field.name] = cursor.read(field.type);
      continue;
    }
    nlohmann::json values = nlohmann::json::array();
    for (int i = 0; i < field.count; ++i) values.push_back(cursor.read(field.type));
    out[field.name] = values;
  }
  if (!cursor.atEnd()) throw std::invalid_argument("bytes after the last field");
  return out;
}

}  // namespace walknet::viewer
