#pragma once
// Where a program finds walknet's shipped configuration (robots, controller parameters,
// target nets, scenarios, deployments, joint maps) at run time: relative to its own
// executable, so that an installed tree, an unpacked .deb and a build tree all work and no
// path of the source tree is compiled in. Installed: <prefix>/bin/../share/walknet/config;
// a build tree has build/share/walknet/config, a link to the source tree's config/ that the
// configure step makes.

#include <string>

namespace walknet {

// The directory, resolved (symbolic links followed, so a build tree names the source
// tree's files). Throws ConfigError if the running program cannot be located.
std::string configDir();
// A file below it, e.g. configFile("robots/stick_insect.yaml").
std::string configFile(const std::string& relative_path);

}  // namespace walknet
