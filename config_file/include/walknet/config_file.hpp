#pragma once
// Reading YAML configuration so that a bad file says which file, which field and what is
// wrong ("geometry.yaml: legs.L1.femur: expected a positive number, found -0.26"), and a
// misspelt key is an error rather than a silently ignored default.

#include <yaml-cpp/yaml.h>

#include <array>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace walknet {

// The message names the file and the field; the bytes of a hostile file it quotes (keys,
// values) appear with control characters as \xNN, so that a NUL cannot cut the message
// short and an escape sequence cannot reach the terminal.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& what);
};

class ConfigNode {
 public:
  // Throws ConfigError naming the file if it cannot be read or is not valid YAML.
  static ConfigNode loadFile(const std::string& file);
  // For tests and embedded defaults; `origin` stands in for the file name in errors.
  static ConfigNode parse(const std::string& text, const std::string& origin);

  // The field path of this node, e.g. "legs.L1.femur".
  const std::string& field() const { return field_; }
  const std::string& file() const { return file_; }

  bool has(const std::string& key) const;
  // A required member; a missing one is an error naming the field.
  ConfigNode operator[](const std::string& key) const;
  std::optional<ConfigNode> optional(const std::string& key) const;
  // The members of a map, in file order, and their keys.
  std::vector<std::string> keys() const;
  // Elements of a sequence.
  std::vector<ConfigNode> elements() const;
  // An error if the map holds a key not in `allowed` (catches typos).
  void allowOnly(std::initializer_list<const char*> allowed) const;

  double number() const;
  double numberIn(double lo, double hi) const;
  double positive() const;
  int integer() const;
  int integerIn(int lo, int hi) const;
  bool boolean() const;
  std::string text() const;
  // A sequence of exactly N numbers.
  template <std::size_t N>
  std::array<double, N> numbers() const {
    auto items = elements();
    if (items.size() != N) fail("expected a list of " + std::to_string(N) + " numbers, found " +
                                std::to_string(items.size()) + " items");
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = items[i].number();
    return out;
  }

  // Convenience: member `key` if present, else `fallback`.
  double numberOr(const std::string& key, double fallback) const;
  bool booleanOr(const std::string& key, bool fallback) const;
  std::string textOr(const std::string& key, const std::string& fallback) const;

  // Throws ConfigError "<file>: <field>: <problem>".
  [[noreturn]] void fail(const std::string& problem) const;

 private:
  ConfigNode(YAML::Node node, std::string file, std::string field)
      : node_(std::move(node)), file_(std::move(file)), field_(std::move(field)) {}
  std::string found() const;

  YAML::Node node_;
  std::string file_;
  std::string field_;
};

}  // namespace walknet
