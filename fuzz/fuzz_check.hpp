#pragma once
// Shared by the harnesses: a failed check prints what is wrong and aborts, so that
// libFuzzer keeps the input as a crash (docs/fuzzing.md).

#include <cmath>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "walknet/config_file.hpp"

namespace walknet::fuzz {

// `text` with every byte outside printable ASCII as \xNN, for the report.
inline std::string escaped(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    }
  }
  return out;
}

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz check failed: %s\n", escaped(what).c_str());
  std::abort();
}

inline void check(bool ok, const std::string& what) {
  if (!ok) fail(what);
}

inline void checkFinite(double x, const std::string& what) {
  if (!std::isfinite(x)) fail(what + " is not finite");
}

// A config parser's error must name the file (the origin given) and say something.
inline void checkConfigError(const ConfigError& e, const std::string& origin) {
  const std::string what = e.what();
  check(what.rfind(origin + ": ", 0) == 0, "the error does not start with the file name: " + what);
  check(what.size() > origin.size() + 4, "the error says nothing: " + what);
  for (unsigned char c : what) check(c >= 0x20 && c != 0x7F, "a control character in the error: " + what);
}

// The fuzz input read as a sequence of values; past its end every read gives 0.
class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool more() const { return pos_ < size_; }
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | byte();
    return v;
  }
  double f64() {
    std::uint64_t bits = (std::uint64_t{u32()} << 32) | u32();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    return x;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace walknet::fuzz
