#pragma once
// Writing the analysers' outputs (summaries, reports, pictures) to their --out directory.

#include <filesystem>
#include <string>

namespace walknet::analysis {

// Replaces `file` with `text`. Throws std::runtime_error naming the file when it cannot.
void writeOutputFile(const std::filesystem::path& file, const std::string& text);

}  // namespace walknet::analysis
