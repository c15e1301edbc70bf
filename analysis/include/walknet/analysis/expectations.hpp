#pragma once
// The measurable claim of a behaviour scenario, checked against the analyser's numbers.
// A scenario file's `expect:` section maps fields of summary.json (dotted paths, list
// elements by number: `recovery.0.steps_to_recover`) to what they must be:
//
//   expect:
//     fell: false                           # equal (booleans, strings, numbers)
//     mean_speed_mps: {min: 0.1}            # at least
//     turning.radius_m: {min: 0.5, max: 2}  # inside
//     gait: {one_of: [tetrapod, wave]}      # one of these
//
// Every field is compared with the summary of the run; a missing field or a null value
// fails its claim (a number that could not be measured does not pass).

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace walknet {
class ConfigNode;
}

namespace walknet::analysis {

struct ClaimResult {
  std::string field;     // e.g. "turning.radius_m"
  std::string claim;     // e.g. ">= 0.5 and <= 2"
  std::string measured;  // the value in the summary, as JSON text ("null", "missing")
  bool passed = false;
};

// Throws ConfigError (naming the file and field) if an entry is not a scalar or a map of
// min / max / one_of.
std::vector<ClaimResult> checkExpectations(const ConfigNode& expect, const nlohmann::json& summary);

// The value at a dotted path ("legs.L1.steps", "recovery.0.steps_to_recover"), or nullptr
// when the path does not exist.
const nlohmann::json* findField(const nlohmann::json& summary, const std::string& path);

// "PASS  fell == false  (measured false)" lines, one per claim.
std::string describeClaims(const std::vector<ClaimResult>& results);

}  // namespace walknet::analysis
