#include "walknet/config_dir.hpp"

#include <filesystem>

#include "walknet/config_file.hpp"

namespace walknet {

std::string configDir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw ConfigError("cannot read /proc/self/exe (" + ec.message() +
                      ") to find walknet's config directory next to the program; give every file with its option");
  // WALKNET_CONFIG_DIR_FROM_BIN: the install layout's path from the programs' directory to
  // the config directory (GNUInstallDirs, e.g. ../share/walknet/config).
  const fs::path dir = self.parent_path() / WALKNET_CONFIG_DIR_FROM_BIN;
  const fs::path resolved = fs::weakly_canonical(dir, ec);
  return (ec ? dir.lexically_normal() : resolved).string();
}

std::string configFile(const std::string& relative_path) { return configDir() + "/" + relative_path; }

}  // namespace walknet
