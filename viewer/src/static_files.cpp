#include "walknet/viewer/static_files.hpp"

#include <algorithm>

namespace walknet::viewer {
namespace {

bool startsWith(const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; }
bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

std::string contentType(const std::string& path) {
  if (endsWith(path, ".html")) return "text/html; charset=utf-8";
  if (endsWith(path, ".js")) return "text/javascript; charset=utf-8";
  if (endsWith(path, ".css")) return "text/css; charset=utf-8";
  if (endsWith(path, ".png")) return "image/png";
  return "";
}

}  // namespace

std::optional<StaticFile> staticFile(const std::string& web_root, const std::string& request_path) {
  std::string path = request_path.substr(0, request_path.find('?'));
  if (path.empty() || path.size() > 256 || path[0] != '/') return std::nullopt;
  const bool clean = std::all_of(path.begin(), path.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
           c == '/' || c == '-';
  });
  if (!clean || path.find("/.") != std::string::npos || path.find("//") != std::string::npos) return std::nullopt;
  if (path == "/") path = "/index.html";
  std::string relative;
  if (startsWith(path, "/three/build/") || startsWith(path, "/three/examples/jsm/"))
    relative = "node_modules" + path;
  else if (path.find('/', 1) == std::string::npos)
    relative = path.substr(1);  // the page's own files, at the top
  else
    return std::nullopt;
  const std::string type = contentType(relative);
  if (type.empty()) return std::nullopt;
  return StaticFile{web_root + "/" + relative, type};
}

}  // namespace walknet::viewer
