#include "walknet/viewer/web_server.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "walknet/viewer/static_files.hpp"

namespace walknet::viewer {
namespace {

using Server = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;

// Nothing a client sends the hub is longer: a subscription list of a few hundred channels.
constexpr std::size_t kMaxClientMessageBytes = 256 * 1024;

class Link final : public ClientLink {
 public:
  Link(Server& server, Handle handle) : server_(server), handle_(std::move(handle)) {}
  void sendText(const std::string& text) override { send(text.data(), text.size(), websocketpp::frame::opcode::text); }
  void sendBinary(const std::vector<std::uint8_t>& bytes) override {
    send(bytes.data(), bytes.size(), websocketpp::frame::opcode::binary);
  }
  std::size_t buffered() const override {
    websocketpp::lib::error_code ec;
    auto con = server_.get_con_from_hdl(handle_, ec);
    return ec ? 0 : con->get_buffered_amount();
  }

 private:
  void send(const void* data, std::size_t size, websocketpp::frame::opcode::value op) {
    websocketpp::lib::error_code ec;  // a connection closing meanwhile: its close handler follows
    server_.send(handle_, data, size, op, ec);
  }
  Server& server_;
  Handle handle_;
};

}  // namespace

struct WebServer::Impl {
  FoxgloveHub& hub;
  std::string web_root;
  Server server;
  std::map<Handle, ClientId, std::owner_less<Handle>> clients;

  Impl(FoxgloveHub& h, std::string root) : hub(h), web_root(std::move(root)) {}

  void serveHttp(Handle handle) {
    auto con = server.get_con_from_hdl(handle);
    const auto file = con->get_request().get_method() == "GET" ? staticFile(web_root, con->get_resource())
                                                               : std::optional<StaticFile>();
    std::ifstream in;
    if (file) in.open(file->path, std::ios::binary);
    if (!file || !in) {
      con->set_status(websocketpp::http::status_code::not_found);
      con->set_body("not found\n");
      return;
    }
    std::ostringstream body;
    body << in.rdbuf();
    con->set_status(websocketpp::http::status_code::ok);
    con->append_header("Content-Type", file->content_type);
    con->append_header("Cache-Control", "no-cache");
    con->set_body(body.str());
  }

  // Only a client that speaks the protocol is upgraded.
  bool validate(Handle handle) {
    auto con = server.get_con_from_hdl(handle);
    for (const std::string& p : con->get_requested_subprotocols())
      if (p == kFoxgloveSubprotocol) {
        con->select_subprotocol(kFoxgloveSubprotocol);
        return true;
      }
    return false;
  }

  void closed(Handle handle) {
    auto it = clients.find(handle);
    if (it == clients.end()) return;
    hub.disconnect(it->second);
    clients.erase(it);
  }
};

WebServer::WebServer(FoxgloveHub& hub, std::string web_root, const std::string& host, std::uint16_t port)
    : impl_(std::make_unique<Impl>(hub, std::move(web_root))) {
  Server& s = impl_->server;
  Impl* impl = impl_.get();
  s.clear_access_channels(websocketpp::log::alevel::all);
  s.clear_error_channels(websocketpp::log::elevel::all);
  s.init_asio();
  s.set_reuse_addr(true);
  s.set_max_message_size(kMaxClientMessageBytes);
  s.set_max_http_body_size(kMaxClientMessageBytes);
  s.set_http_handler([impl](Handle h) { impl->serveHttp(h); });
  s.set_validate_handler([impl](Handle h) { return impl->validate(h); });
  s.set_open_handler([impl](Handle h) { impl->clients[h] = impl->hub.connect(std::make_unique<Link>(impl->server, h)); });
  s.set_close_handler([impl](Handle h) { impl->closed(h); });
  s.set_fail_handler([impl](Handle h) { impl->closed(h); });
  s.set_message_handler([impl](Handle h, Server::message_ptr msg) {
    auto it = impl->clients.find(h);
    if (it == impl->clients.end()) return;
    if (msg->get_opcode() == websocketpp::frame::opcode::text)
      impl->hub.receiveText(it->second, msg->get_payload());
    else
      impl->hub.receiveBinary(it->second, msg->get_payload().size());
  });
  websocketpp::lib::error_code ec;
  const auto address = asio::ip::make_address(host, ec);
  if (ec) throw std::runtime_error("not an IP address: " + host);
  s.listen(asio::ip::tcp::endpoint(address, port), ec);
  if (ec) throw std::runtime_error("cannot listen on " + host + ":" + std::to_string(port) + ": " + ec.message());
  s.start_accept(ec);
  if (ec) throw std::runtime_error("cannot accept on " + host + ":" + std::to_string(port) + ": " + ec.message());
}

WebServer::~WebServer() {
  websocketpp::lib::error_code ec;
  impl_->server.stop_listening(ec);
  for (auto& [handle, id] : impl_->clients) impl_->server.close(handle, websocketpp::close::status::going_away, "", ec);
  impl_->server.poll();
}

std::uint16_t WebServer::port() const {
  websocketpp::lib::error_code ec;
  return impl_->server.get_local_endpoint(ec).port();
}

void WebServer::poll() { impl_->server.poll(); }

}  // namespace walknet::viewer
