#pragma once
// Which file of the page's directory answers an HTTP request path. The path is hostile
// (it comes from whoever reaches the port): only the page's own files and three.js's
// build and add-ons are served, never a path with "..", a hidden name, a backslash or a
// character outside [A-Za-z0-9._/-]. Pure.

#include <optional>
#include <string>

namespace walknet::viewer {

struct StaticFile {
  std::string path;          // below the web root
  std::string content_type;
};

// "/" is index.html; "/three/..." is node_modules/three/{build,examples/jsm}/...; a query
// ("?...") is ignored. Empty for anything else.
std::optional<StaticFile> staticFile(const std::string& web_root, const std::string& request_path);

}  // namespace walknet::viewer
