// parseScenario (loadScenario's parser) on arbitrary text.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "walknet/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walknet;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const WorldConfig w = parseScenario(text, "/fuzz/scenario.yaml");
    fuzz::check(w.dt >= 1e-4 && w.dt <= 0.1, "dt in range");
    for (const Block& b : w.blocks) fuzz::check(b.x_lo < b.x_hi && b.y_lo < b.y_hi && b.height > 0, "block");
    for (std::size_t k = 1; k < w.steps.size(); ++k) fuzz::check(w.steps[k - 1].x < w.steps[k].x, "steps by x");
    for (const TileField& t : w.tiles)
      fuzz::check(t.x_lo < t.x_hi && t.y_lo < t.y_hi && t.size > 0 && t.height_lo < t.height_hi &&
                      std::ceil((t.x_hi - t.x_lo) / t.size) * std::ceil((t.y_hi - t.y_lo) / t.size) <= kMaxTilesPerField,
                  "tiles");
    fuzz::check(w.leg_compliance >= 0 && w.leg_compliance <= 0.1, "leg_compliance");
    for (const auto& p : w.pull) fuzz::check(p.window.from < p.window.to, "pull window");
    for (const auto& c : w.clamp_foot) fuzz::check(c.window.from < c.window.to, "clamp window");
  } catch (const ConfigError& e) {
    fuzz::checkConfigError(e, "/fuzz/scenario.yaml");
  }
  return 0;
}
