#include "walknet/config_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace walknet {

namespace {
std::string withoutControlCharacters(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (unsigned char c : text) {
    if (c < 0x20 || c == 0x7F) {
      static constexpr char kHex[] = "0123456789ABCDEF";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xF];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}
}  // namespace

ConfigError::ConfigError(const std::string& what) : std::runtime_error(withoutControlCharacters(what)) {}

ConfigNode ConfigNode::loadFile(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file + ": cannot open the file (does it exist and is it readable?)");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), file);
}

ConfigNode ConfigNode::parse(const std::string& text, const std::string& origin) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) throw ConfigError(origin + ": expected a YAML map at the top level");
    return ConfigNode(root, origin, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin + ": line " + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

void ConfigNode::fail(const std::string& problem) const {
  throw ConfigError(file_ + ": " + (field_.empty() ? std::string("(top level)") : field_) + ": " + problem);
}

std::string ConfigNode::found() const {
  if (!node_ || node_.IsNull()) return "nothing";
  if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
  if (node_.IsSequence()) return "a list";
  return "a map";
}

bool ConfigNode::has(const std::string& key) const { return node_.IsMap() && node_[key]; }

ConfigNode ConfigNode::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("expected a map with the field '" + key + "', found " + found());
  const std::string child = field_.empty() ? key : field_ + "." + key;
  YAML::Node value = node_[key];
  if (!value) throw ConfigError(file_ + ": " + child + ": missing (required)");
  return ConfigNode(value, file_, child);
}

std::optional<ConfigNode> ConfigNode::optional(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

std::vector<std::string> ConfigNode::keys() const {
  if (!node_.IsMap()) fail("expected a map, found " + found());
  std::vector<std::string> out;
  for (const auto& item : node_) {
    // as<std::string>() throws YAML::BadConversion (not a ConfigError) on a key that is a
    // list or a map, e.g. "? [a, b]: 1" or "{[1]: 2}".
    if (!item.first.IsScalar()) fail("expected a map with plain keys, found a key that is empty, a list or a map");
    out.push_back(item.first.Scalar());
  }
  return out;
}

std::vector<ConfigNode> ConfigNode::elements() const {
  if (!node_.IsSequence()) fail("expected a list, found " + found());
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i)
    out.push_back(ConfigNode(node_[i], file_, field_ + "[" + std::to_string(i) + "]"));
  return out;
}

void ConfigNode::allowOnly(std::initializer_list<const char*> allowed) const {
  for (const auto& key : keys()) {
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      const std::string child = field_.empty() ? key : field_ + "." + key;
      throw ConfigError(file_ + ": " + child + ": unknown field (known here: " + list + ")");
    }
  }
}

double ConfigNode::number() const {
  if (!node_.IsScalar()) fail("expected a number, found " + found());
  double value = 0;
  if (!YAML::convert<double>::decode(node_, value) || !std::isfinite(value))
    fail("expected a finite number, found " + found());
  return value;
}

double ConfigNode::numberIn(double lo, double hi) const {
  const double value = number();
  if (value < lo || value > hi) {
    std::ostringstream msg;
    msg << "expected a number in [" << lo << ", " << hi << "], found " << value;
    fail(msg.str());
  }
  return value;
}

double ConfigNode::positive() const {
  const double value = number();
  if (!(value > 0)) fail("expected a positive number, found " + found());
  return value;
}

int ConfigNode::integer() const {
  int value = 0;
  if (!node_.IsScalar() || !YAML::convert<int>::decode(node_, value)) fail("expected a whole number, found " + found());
  return value;
}

int ConfigNode::integerIn(int lo, int hi) const {
  const int value = integer();
  if (value < lo || value > hi)
    fail("expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " +
         std::to_string(value));
  return value;
}

bool ConfigNode::boolean() const {
  bool value = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, value))
    fail("expected true or false, found " + found());
  return value;
}

std::string ConfigNode::text() const {
  if (!node_.IsScalar()) fail("expected a text value, found " + found());
  return node_.Scalar();
}

double ConfigNode::numberOr(const std::string& key, double fallback) const {
  return has(key) ? (*this)[key].number() : fallback;
}
bool ConfigNode::booleanOr(const std::string& key, bool fallback) const {
  return has(key) ? (*this)[key].boolean() : fallback;
}
std::string ConfigNode::textOr(const std::string& key, const std::string& fallback) const {
  return has(key) ? (*this)[key].text() : fallback;
}

}  // namespace walknet
