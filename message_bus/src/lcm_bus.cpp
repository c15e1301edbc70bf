// The only file of walknet that includes LCM. udpm:// (every multi-process run) is read and
// written by walknet's own socket code in LCM's wire format (lcm_packet.hpp says why);
// LCM's library serves the in-process providers (memq://) and the others it knows.
#include "walknet/message_bus/lcm_bus.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <lcm/lcm-cpp.hpp>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <optional>
#include <stdexcept>

#include "walknet/clock.hpp"
#include "walknet/message_bus/lcm_packet.hpp"
#include <spdlog/spdlog.h>

namespace walknet {
namespace {

// LCM's default of 30 queued messages per subscription is too small for a lockstep world
// that publishes a burst of 14 messages per tick to a slow reader.
constexpr int kQueueCapacity = 1000;
// The kernel's receive queue is the udpm queue: room for several lockstep bursts of every
// process (SO_RCVBUFFORCE where allowed, else what net.core.rmem_max grants).
constexpr int kReceiveBufferBytes = 4 << 20;
// Datagrams read per handle() call before returning, so a flood cannot hold a loop forever.
constexpr int kMaxDatagramsPerHandle = 4096;
// Where dropped datagrams are counted: they have no channel that can be trusted.
constexpr const char* kUdpmDropChannel = "(udpm datagram)";

std::string effectiveUrl(const std::string& url) {
  if (!url.empty()) return url;
  const char* env = std::getenv("LCM_DEFAULT_URL");
  return env && *env ? env : "udpm://239.255.76.67:7667?ttl=0";
}

std::runtime_error openError(const std::string& url, const std::string& detail) {
  return std::runtime_error("cannot open LCM URL '" + url + "' (" + detail +
                            "): check its spelling (e.g. udpm://239.255.76.67:7667?ttl=0 or memq://) and, for udpm, "
                            "that a multicast route exists (ip route add 224.0.0.0/4 dev lo)");
}

// One UDP multicast group: a socket joined to it for receiving and one for sending, as
// LCM's udpm provider sets them up (SO_REUSEADDR/SO_REUSEPORT so every process on the
// host receives the group, multicast loopback on, the URL's TTL).
class UdpmSocket {
 public:
  UdpmSocket(const std::string& url, const UdpmAddress& a) {
    sockaddr_in group{};
    group.sin_family = AF_INET;
    group.sin_port = htons(a.port);
    inet_pton(AF_INET, a.group.c_str(), &group.sin_addr);
    group_ = group;

    send_fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    recv_fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    if (send_fd_ < 0 || recv_fd_ < 0) throw openError(url, std::string("socket: ") + std::strerror(errno));
    const unsigned char ttl = static_cast<unsigned char>(a.ttl), loop = 1;
    if (setsockopt(send_fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl) < 0 ||
        setsockopt(send_fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop) < 0)
      throw openError(url, std::string("multicast options: ") + std::strerror(errno));

    const int one = 1;
    setsockopt(recv_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    setsockopt(recv_fd_, SOL_SOCKET, SO_REUSEPORT, &one, sizeof one);
    const int want = a.recv_buf_size > 0 ? a.recv_buf_size : kReceiveBufferBytes;
    if (setsockopt(recv_fd_, SOL_SOCKET, SO_RCVBUFFORCE, &want, sizeof want) < 0)
      setsockopt(recv_fd_, SOL_SOCKET, SO_RCVBUF, &want, sizeof want);
    sockaddr_in any{};
    any.sin_family = AF_INET;
    any.sin_port = htons(a.port);
    any.sin_addr.s_addr = htonl(INADDR_ANY);
    if (bind(recv_fd_, reinterpret_cast<sockaddr*>(&any), sizeof any) < 0)
      throw openError(url, std::string("bind to port ") + std::to_string(a.port) + ": " + std::strerror(errno));
    ip_mreq membership{};
    membership.imr_multiaddr = group.sin_addr;
    membership.imr_interface.s_addr = htonl(INADDR_ANY);
    if (setsockopt(recv_fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &membership, sizeof membership) < 0)
      throw openError(url, std::string("joining the multicast group: ") + std::strerror(errno));
    fcntl(recv_fd_, F_SETFL, fcntl(recv_fd_, F_GETFL) | O_NONBLOCK);
  }
  ~UdpmSocket() {
    if (send_fd_ >= 0) close(send_fd_);
    if (recv_fd_ >= 0) close(recv_fd_);
  }
  UdpmSocket(const UdpmSocket&) = delete;
  UdpmSocket& operator=(const UdpmSocket&) = delete;

  bool send(const std::vector<std::uint8_t>& datagram) {
    return sendto(send_fd_, datagram.data(), datagram.size(), 0, reinterpret_cast<const sockaddr*>(&group_),
                  sizeof group_) == static_cast<ssize_t>(datagram.size());
  }
  // Waits at most `timeout` for a datagram; false on timeout or a signal.
  bool wait(std::chrono::microseconds timeout) {
    pollfd p{recv_fd_, POLLIN, 0};
    const timespec t = timespecOf(timeout);
    return ppoll(&p, 1, &t, nullptr) > 0;
  }
  // The kernel stamps every datagram it queues; receive() then returns the stamp.
  bool stampArrivals() {
    const int one = 1;
    return setsockopt(recv_fd_, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one) == 0;
  }
  // Only datagrams `filter` passes reach the socket's queue; none: all of them.
  bool filter(const std::optional<std::vector<sock_filter>>& program) {
    if (!program) {
      const int none = 0;
      return setsockopt(recv_fd_, SOL_SOCKET, SO_DETACH_FILTER, &none, sizeof none) == 0 || errno == ENOENT;
    }
    sock_fprog fprog{static_cast<unsigned short>(program->size()), const_cast<sock_filter*>(program->data())};
    return setsockopt(recv_fd_, SOL_SOCKET, SO_ATTACH_FILTER, &fprog, sizeof fprog) == 0;
  }
  // Reads the waiting datagrams, up to kBatch, in one system call (a tick's burst is one
  // call, not one per datagram); returns how many, 0 when none is waiting.
  int receiveBatch() {
    for (int i = 0; i < kBatch; ++i) {
      iovecs_[i] = {buffers_[i].data(), buffers_[i].size()};
      headers_[i] = {};
      headers_[i].msg_hdr.msg_iov = &iovecs_[i];
      headers_[i].msg_hdr.msg_iovlen = 1;
      headers_[i].msg_hdr.msg_control = controls_[i].bytes;
      headers_[i].msg_hdr.msg_controllen = sizeof controls_[i].bytes;
    }
    for (;;) {
      const int n = recvmmsg(recv_fd_, headers_.data(), kBatch, MSG_DONTWAIT | MSG_TRUNC, nullptr);
      if (n < 0 && errno == EINTR) continue;
      return n < 0 ? 0 : n;
    }
  }
  // Datagram i of the last batch: its bytes, its size before truncation (more than
  // kDatagramBytes: it was cut), and its kernel stamp if the socket stamps arrivals.
  const std::uint8_t* data(int i) const { return buffers_[i].data(); }
  std::size_t size(int i) const { return headers_[i].msg_len; }
  std::optional<std::chrono::nanoseconds> arrival(int i) {
    msghdr& message = headers_[i].msg_hdr;
    for (cmsghdr* c = CMSG_FIRSTHDR(&message); c; c = CMSG_NXTHDR(&message, c))
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS && c->cmsg_len >= CMSG_LEN(sizeof(timespec))) {
        timespec at;
        std::memcpy(&at, CMSG_DATA(c), sizeof at);
        return std::chrono::seconds(at.tv_sec) + std::chrono::nanoseconds(at.tv_nsec);
      }
    return std::nullopt;
  }
  static constexpr std::size_t kDatagramBytes = 65536;

 private:
  static constexpr int kBatch = 16;
  int send_fd_ = -1, recv_fd_ = -1;
  sockaddr_in group_{};
  std::array<std::array<std::uint8_t, kDatagramBytes>, kBatch> buffers_{};
  std::array<iovec, kBatch> iovecs_{};
  std::array<mmsghdr, kBatch> headers_{};
  struct Control {
    alignas(cmsghdr) char bytes[CMSG_SPACE(sizeof(timespec))];
  };
  std::array<Control, kBatch> controls_{};
};

}  // namespace

struct LcmBus::Impl {
  std::unique_ptr<UdpmSocket> udpm;  // udpm:// URLs
  std::unique_ptr<lcm::LCM> lcm;     // every other URL
  lcm::Subscription* lcm_all = nullptr;
  std::uint32_t seqno = 0;
  std::vector<std::uint8_t> datagram;
};

LcmBus::LcmBus(const std::string& url) : impl_(std::make_unique<Impl>()), url_(effectiveUrl(url)) {
  if (url_.compare(0, 7, "udpm://") == 0) {
    try {
      impl_->udpm = std::make_unique<UdpmSocket>(url_, parseUdpmUrl(url_));
    } catch (const std::invalid_argument& e) {
      throw openError(url_, e.what());
    }
    return;
  }
  impl_->lcm = std::make_unique<lcm::LCM>(url_);
  if (!impl_->lcm->good()) throw openError(url_, "LCM cannot open it");
  impl_->lcm_all = impl_->lcm->subscribeFunction<LcmBus*>(
      ".*",
      [](const lcm::ReceiveBuffer* rbuf, const std::string& channel, LcmBus* bus) {
        if (bus->stamp_arrivals_) bus->arrival_ = std::chrono::microseconds(rbuf->recv_utime);
        bus->deliver(channel, rbuf->data, rbuf->data_size);
      },
      this);
  impl_->lcm_all->setQueueCapacity(kQueueCapacity);
}

LcmBus::~LcmBus() {
  if (impl_->lcm_all) impl_->lcm->unsubscribe(impl_->lcm_all);
}

void LcmBus::publishRaw(const std::string& channel, const void* data, std::size_t size) {
  if (impl_->udpm) {
    if (!writeLcmPacket(impl_->seqno++, channel, data, size, impl_->datagram))
      return drops().drop(channel, "not published: channel or message too long for one LCM datagram");
    if (!impl_->udpm->send(impl_->datagram)) drops().drop(channel, "publish failed (network down?)");
    return;
  }
  if (impl_->lcm->publish(channel, data, static_cast<unsigned int>(size)) != 0)
    drops().drop(channel, "publish failed (message too large or network down)");
}

void LcmBus::stampArrivals() {
  if (impl_->udpm && !impl_->udpm->stampArrivals())
    throw std::runtime_error("the kernel does not stamp datagrams (SO_TIMESTAMPNS) on " + url_ + ": " +
                             std::strerror(errno));
  stamp_arrivals_ = true;
}

void LcmBus::subscriptionsChanged() {
  if (!impl_->udpm) return;
  const ChannelSet channels = subscribedChannels();
  const auto program = channels.any ? std::nullopt : lcmChannelFilter(channels.names);
  // Without the filter every datagram of the group still arrives and is sorted here: slower, not wrong.
  if (!impl_->udpm->filter(program))
    spdlog::warn("the kernel refused the channel filter ({}): this process reads every datagram on {}",
                 std::strerror(errno), url_);
}

int LcmBus::handle(std::chrono::microseconds timeout) {
  if (!impl_->udpm) {
    int handled = 0;
    int rc = impl_->lcm->handleTimeout(static_cast<int>(std::chrono::ceil<std::chrono::milliseconds>(timeout).count()));
    while (rc > 0) {
      ++handled;
      rc = impl_->lcm->handleTimeout(0);
    }
    // A signal (SIGINT/SIGTERM asking the program to stop) interrupts LCM's select(): not
    // an error, the caller's loop sees stopRequested() next.
    if (rc < 0 && errno == EINTR) return handled;
    if (rc < 0) throw std::runtime_error("LCM handle failed on " + url_);
    return handled;
  }
  int handled = 0;
  UdpmSocket& socket = *impl_->udpm;
  if (!socket.wait(timeout)) return 0;
  for (int read = 0; read < kMaxDatagramsPerHandle;) {
    const int n = socket.receiveBatch();
    if (n == 0) break;
    read += n;
    for (int i = 0; i < n; ++i) {
      ++datagrams_read_;
      arrival_ = socket.arrival(i);
      const std::size_t size = socket.size(i);
      std::string why;
      const auto packet =
          size > UdpmSocket::kDatagramBytes ? std::nullopt : parseLcmPacket(socket.data(i), size, why);
      if (!packet) {
        drops().drop(kUdpmDropChannel, why.empty() ? "datagram larger than 64 KiB" : why);
        continue;
      }
      if (deliver(std::string(packet->channel), packet->payload, packet->size)) ++handled;
    }
  }
  return handled;
}

}  // namespace walknet
