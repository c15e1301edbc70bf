// parseDeployment (loadDeployment's parser) on arbitrary text; an accepted deployment's
// launch commands are built too (they index hosts by name).
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "walknet/launcher/deployment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace walknet;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Deployment d = parseDeployment(text, "fuzz_deployment.yaml", "/opt/walknet/bin");
    fuzz::check(!d.processes.empty(), "an accepted deployment starts something");
    for (const ProcessSpec& p : d.processes) {
      fuzz::check(!p.program.empty(), "a process has a program");
      fuzz::check(!launchCommand(d, p).empty(), "a launch command");
    }
    (void)udpmTtl(d.lcm_url);
  } catch (const ConfigError& e) {
    fuzz::checkConfigError(e, "fuzz_deployment.yaml");
  }
  return 0;
}
