#include "walknet/message_bus/lcm_packet.hpp"

#include <arpa/inet.h>

#include <cstring>
#include <stdexcept>

namespace walknet {
namespace {

std::uint32_t readBigEndian32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

void appendBigEndian32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

int parseInt(const std::string& text, const std::string& what, const std::string& url, long lo, long hi) {
  std::size_t used = 0;
  long value = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || value < lo || value > hi)
    throw std::invalid_argument("LCM URL '" + url + "': " + what + " '" + text + "' is not a whole number in " +
                                std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<int>(value);
}

}  // namespace

std::optional<LcmPacket> parseLcmPacket(const std::uint8_t* datagram, std::size_t size, std::string& why) {
  if (size < kLcmHeaderBytes) {
    why = "datagram of " + std::to_string(size) + " bytes is shorter than an LCM header";
    return std::nullopt;
  }
  const std::uint32_t magic = readBigEndian32(datagram);
  if (magic == kLcmFragmentMagic) {
    why = "fragmented LCM message (walknet messages fit one datagram)";
    return std::nullopt;
  }
  if (magic != kLcmShortMagic) {
    why = "not an LCM datagram (bad magic)";
    return std::nullopt;
  }
  if (size - kLcmHeaderBytes > kMaxShortMessage) {
    why = "datagram longer than an LCM short message";
    return std::nullopt;
  }
  const auto* channel = reinterpret_cast<const char*>(datagram + kLcmHeaderBytes);
  const std::size_t room = size - kLcmHeaderBytes;
  const void* nul = std::memchr(channel, 0, room < kMaxChannelBytes + 1 ? room : kMaxChannelBytes + 1);
  if (nul == nullptr) {
    why = "no channel name of 1.." + std::to_string(kMaxChannelBytes) + " characters ending in NUL";
    return std::nullopt;
  }
  const std::size_t length = static_cast<std::size_t>(static_cast<const char*>(nul) - channel);
  if (length == 0) {
    why = "empty channel name";
    return std::nullopt;
  }
  for (std::size_t i = 0; i < length; ++i)
    if (channel[i] < 0x21 || channel[i] > 0x7e) {
      why = "channel name with a byte outside printable ASCII";
      return std::nullopt;
    }
  LcmPacket packet;
  packet.channel = std::string_view(channel, length);
  packet.payload = datagram + kLcmHeaderBytes + length + 1;
  packet.size = size - kLcmHeaderBytes - length - 1;
  return packet;
}

bool writeLcmPacket(std::uint32_t seqno, std::string_view channel, const void* payload, std::size_t size,
                    std::vector<std::uint8_t>& out) {
  if (channel.empty() || channel.size() > kMaxChannelBytes || channel.size() + 1 + size > kMaxShortMessage)
    return false;
  out.clear();
  out.reserve(kLcmHeaderBytes + channel.size() + 1 + size);
  appendBigEndian32(out, kLcmShortMagic);
  appendBigEndian32(out, seqno);
  out.insert(out.end(), channel.begin(), channel.end());
  out.push_back(0);
  const auto* bytes = static_cast<const std::uint8_t*>(payload);
  out.insert(out.end(), bytes, bytes + size);
  return true;
}

UdpmAddress parseUdpmUrl(const std::string& url) {
  const std::string scheme = "udpm://";
  if (url.compare(0, scheme.size(), scheme) != 0)
    throw std::invalid_argument("LCM URL '" + url + "' is not udpm://GROUP:PORT?ttl=N");
  UdpmAddress address;
  std::string rest = url.substr(scheme.size());
  std::string options;
  if (const auto q = rest.find('?'); q != std::string::npos) {
    options = rest.substr(q + 1);
    rest = rest.substr(0, q);
  }
  if (!rest.empty()) {
    const auto colon = rest.find(':');
    address.group = rest.substr(0, colon);
    if (colon != std::string::npos) address.port = static_cast<std::uint16_t>(parseInt(rest.substr(colon + 1), "port", url, 1, 65535));
  }
  in_addr group{};
  if (inet_pton(AF_INET, address.group.c_str(), &group) != 1 || (ntohl(group.s_addr) >> 28) != 0xE)
    throw std::invalid_argument("LCM URL '" + url + "': '" + address.group +
                                "' is not an IPv4 multicast group (224.0.0.0 to 239.255.255.255)");
  std::size_t start = 0;
  while (start < options.size()) {
    const auto end = options.find('&', start);
    const std::string option = options.substr(start, end == std::string::npos ? std::string::npos : end - start);
    start = end == std::string::npos ? options.size() : end + 1;
    const auto eq = option.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = option.substr(0, eq), value = option.substr(eq + 1);
    if (key == "ttl") address.ttl = parseInt(value, "ttl", url, 0, 255);
    if (key == "recv_buf_size") address.recv_buf_size = parseInt(value, "recv_buf_size", url, 0, 1 << 30);
  }
  return address;
}

std::optional<std::vector<sock_filter>> lcmChannelFilter(const std::vector<std::string>& channels) {
  constexpr std::uint32_t kUdpHeader = 8, kChannelAt = kUdpHeader + kLcmHeaderBytes;
  constexpr std::uint32_t kPass = 0xffffffffu, kDrop = 0;  // bytes of the datagram to keep
  constexpr std::size_t kMaxInstructions = 4096;           // BPF_MAXINSNS
  std::vector<sock_filter> program = {
      BPF_STMT(BPF_LD | BPF_W | BPF_ABS, kUdpHeader),  // the magic
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, kLcmShortMagic, 1, 0),
      BPF_STMT(BPF_RET | BPF_K, kPass),
  };
  for (const std::string& channel : channels) {
    if (channel.empty() || channel.size() > kMaxChannelBytes) continue;  // no short message carries it
    // The channel's bytes and its NUL, compared 4, 2 and 1 at a time; every mismatch
    // jumps to the next channel's block, whose start is only known once this one is built.
    std::string name(channel);
    name.push_back('\0');
    const auto n = static_cast<std::uint32_t>(name.size());
    auto byte = [&name](std::uint32_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(name[i])); };
    std::vector<sock_filter> block = {
        BPF_STMT(BPF_LD | BPF_W | BPF_LEN, 0),
        BPF_JUMP(BPF_JMP | BPF_JGE | BPF_K, kChannelAt + n, 0, 0),  // shorter: not this channel
    };
    std::uint32_t i = 0;
    for (; i + 4 <= n; i += 4) {
      block.push_back(BPF_STMT(BPF_LD | BPF_W | BPF_ABS, kChannelAt + i));
      block.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, byte(i) << 24 | byte(i + 1) << 16 | byte(i + 2) << 8 | byte(i + 3), 0, 0));
    }
    if (i + 2 <= n) {
      block.push_back(BPF_STMT(BPF_LD | BPF_H | BPF_ABS, kChannelAt + i));
      block.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, byte(i) << 8 | byte(i + 1), 0, 0));
      i += 2;
    }
    if (i < n) {
      block.push_back(BPF_STMT(BPF_LD | BPF_B | BPF_ABS, kChannelAt + i));
      block.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, byte(i), 0, 0));
    }
    block.push_back(BPF_STMT(BPF_RET | BPF_K, kPass));
    for (std::size_t j = 0; j < block.size(); ++j)
      if (BPF_CLASS(block[j].code) == BPF_JMP) block[j].jf = static_cast<std::uint8_t>(block.size() - j - 1);
    program.insert(program.end(), block.begin(), block.end());
  }
  program.push_back(BPF_STMT(BPF_RET | BPF_K, kDrop));
  if (program.size() > kMaxInstructions) return std::nullopt;
  return program;
}

}  // namespace walknet
