#pragma once
// The view's transport: one port on which HTTP GET serves the page (static_files.hpp) and
// a WebSocket upgrade with subprotocol foxglove.websocket.v1 becomes a FoxgloveHub client
// (websocketpp on standalone asio). Single-threaded: poll() runs what is ready, so the
// program's one loop reads the bus and serves the clients in turn, without locks.

#include <cstdint>
#include <memory>
#include <string>

#include "walknet/viewer/foxglove_hub.hpp"

namespace walknet::viewer {

class WebServer {
 public:
  // Listens on host:port (port 0: one the system picks). Throws std::runtime_error if it
  // cannot.
  WebServer(FoxgloveHub& hub, std::string web_root, const std::string& host, std::uint16_t port);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  std::uint16_t port() const;
  // Runs the socket work that is ready, without waiting.
  void poll();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace walknet::viewer
