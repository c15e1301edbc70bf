#include "walknet/analysis/expectations.hpp"

#include <sstream>

#include "walknet/config_file.hpp"

namespace walknet::analysis {
namespace {

std::string numberText(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The expected scalar as JSON of the type the YAML text suggests: true/false, a number,
// or a string.
nlohmann::json scalarOf(const ConfigNode& node) {
  const std::string text = node.text();
  if (text == "true" || text == "false") return node.boolean();
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  return text;
}

bool equalValues(const nlohmann::json& expected, const nlohmann::json& measured) {
  if (expected.is_number() && measured.is_number())
    return expected.get<double>() == measured.get<double>();
  return expected == measured;
}

}  // namespace

const nlohmann::json* findField(const nlohmann::json& summary, const std::string& path) {
  const nlohmann::json* node = &summary;
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const std::size_t dot = path.find('.', begin);
    const std::string key = path.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
    if (node->is_object()) {
      const auto it = node->find(key);
      if (it == node->end()) return nullptr;
      node = &*it;
    } else if (node->is_array()) {
      std::size_t used = 0;
      std::size_t i = 0;
      try {
        i = std::stoul(key, &used);
      } catch (const std::exception&) {
        return nullptr;
      }
      if (used != key.size() || i >= node->size()) return nullptr;
      node = &(*node)[i];
    } else {
      return nullptr;
    }
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  return node;
}

std::vector<ClaimResult> checkExpectations(const ConfigNode& expect, const nlohmann::json& summary) {
  std::vector<ClaimResult> results;
  for (const std::string& field : expect.keys()) {
    const ConfigNode spec = expect[field];
    ClaimResult r;
    r.field = field;
    const nlohmann::json* measured = findField(summary, field);
    r.measured = measured ? measured->dump() : "missing";
    bool is_map = true;
    try {
      spec.keys();
    } catch (const ConfigError&) {
      is_map = false;  // a scalar to compare with (scalarOf reports anything else)
    }
    if (is_map) {
      spec.allowOnly({"min", "max", "one_of"});
      std::vector<std::string> parts;
      bool ok = measured != nullptr;
      if (const auto lo = spec.optional("min")) {
        const double v = lo->number();
        parts.push_back(">= " + numberText(v));
        ok = ok && measured->is_number() && measured->get<double>() >= v;
      }
      if (const auto hi = spec.optional("max")) {
        const double v = hi->number();
        parts.push_back("<= " + numberText(v));
        ok = ok && measured->is_number() && measured->get<double>() <= v;
      }
      if (const auto options = spec.optional("one_of")) {
        std::string list;
        bool any = false;
        for (const ConfigNode& o : options->elements()) {
          const nlohmann::json value = scalarOf(o);
          list += (list.empty() ? "" : ", ") + value.dump();
          any = any || (measured && equalValues(value, *measured));
        }
        if (list.empty()) options->fail("expected a list of allowed values, found an empty list");
        parts.push_back("one of [" + list + "]");
        ok = ok && any;
      }
      for (std::size_t i = 0; i < parts.size(); ++i) r.claim += (i ? " and " : "") + parts[i];
      r.passed = ok;
    } else {
      const nlohmann::json value = scalarOf(spec);
      r.claim = "== " + value.dump();
      r.passed = measured && equalValues(value, *measured);
    }
    results.push_back(r);
  }
  return results;
}

std::string describeClaims(const std::vector<ClaimResult>& results) {
  std::ostringstream out;
  for (const ClaimResult& r : results)
    out << (r.passed ? "PASS  " : "FAIL  ") << r.field << " " << r.claim << "  (measured " << r.measured << ")\n";
  return out.str();
}

}  // namespace walknet::analysis
