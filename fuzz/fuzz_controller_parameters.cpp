// parseControllerParameters (loadControllerParameters' parser) on arbitrary text.
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "walknet/leg_agent/parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walknet;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ControllerParameters p = parseControllerParameters(text, "fuzz_controller.yaml");
    fuzz::check(p.step.step_length > 0 && p.step.body_height > 0, "step sizes positive");
    fuzz::check(p.coordination.rule2_end >= p.coordination.rule2_start, "rule 2 window ordered");
    fuzz::check(p.timing.input_timeout > 0 && p.timing.neighbour_timeout > 0, "timeouts positive");
  } catch (const ConfigError& e) {
    fuzz::checkConfigError(e, "fuzz_controller.yaml");
  }
  return 0;
}
