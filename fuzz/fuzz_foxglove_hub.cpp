// walknet_view's Foxglove protocol server (FoxgloveHub) on arbitrary client messages: the
// input is a sequence of client text messages separated by NUL bytes, and between them the
// robot's channels publish. Whatever a client sends, the hub neither throws nor crashes,
// every text it sends back is JSON with an "op", every message frame has its header, and
// each rejected message is answered with a status.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "walknet/viewer/foxglove_hub.hpp"

namespace {

using namespace walknet;

struct Sent {
  std::vector<std::string> texts;
  std::vector<std::vector<std::uint8_t>> frames;
};

class RecordingLink final : public viewer::ClientLink {
 public:
  explicit RecordingLink(Sent& sent) : sent_(sent) {}
  void sendText(const std::string& text) override { sent_.texts.push_back(text); }
  void sendBinary(const std::vector<std::uint8_t>& bytes) override { sent_.frames.push_back(bytes); }
  std::size_t buffered() const override { return 0; }

 private:
  Sent& sent_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FakeClock clock;
  viewer::FoxgloveHub hub(clock, 60.0, "fuzz");
  const viewer::ChannelId body = hub.addChannel({"WALK_BODY_STATE", "walknet.body_state_t", R"({"type":"object"})", false});
  const viewer::ChannelId terrain = hub.addChannel({"walknet_view/terrain", "walknet.terrain", R"({"type":"object"})", true});
  hub.publish(terrain, 1, R"({"blocks":[]})");
  Sent sent;
  const viewer::ClientId client = hub.connect(std::make_unique<RecordingLink>(sent));
  std::size_t start = 0, messages = 0;
  for (std::size_t i = 0; i <= size; ++i) {
    if (i < size && data[i] != 0) continue;
    const std::string text(reinterpret_cast<const char*>(data) + start, i - start);
    start = i + 1;
    const auto rejected_before = hub.counts().rejected_client_messages;
    const std::size_t texts_before = sent.texts.size();
    hub.receiveText(client, text);
    ++messages;
    if (hub.counts().rejected_client_messages > rejected_before)
      fuzz::check(sent.texts.size() > texts_before, "a rejected client message was not answered");
    clock.advance(std::chrono::milliseconds(20));
    if (hub.wanted(body)) hub.publish(body, 1000 + messages, R"({"tick":1})");
  }
  hub.receiveBinary(client, size);
  for (const std::string& t : sent.texts) {
    const nlohmann::json j = nlohmann::json::parse(t, nullptr, false);
    fuzz::check(!j.is_discarded() && j.is_object() && j.contains("op"), "the hub sent text that is not an op: " + t);
  }
  for (const auto& f : sent.frames) fuzz::check(f.size() >= 13 && f[0] == 0x01, "a message frame without its header");
  hub.disconnect(client);
  fuzz::check(hub.clientCount() == 0, "the client is still connected");
  return 0;
}
