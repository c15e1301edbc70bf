#include "walknet/analysis/output_file.hpp"

#include <fstream>
#include <stdexcept>

namespace walknet::analysis {

void writeOutputFile(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string() + " (is the --out directory writable?)");
}

}  // namespace walknet::analysis
