#include "walknet/actuator/socket_can_bus.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace walknet {
namespace {

static_assert(can_error::kBusOff == CAN_ERR_BUSOFF && can_error::kController == CAN_ERR_CRTL &&
                  can_error::kNoAck == CAN_ERR_ACK && can_error::kRestarted == CAN_ERR_RESTARTED,
              "can_error constants must equal <linux/can/error.h>");

std::string errnoText() { return std::strerror(errno); }

// Reads up to this many frames per receive() call, so one flooded bus cannot starve a cycle.
constexpr int kMaxFramesPerReceive = 256;

}  // namespace

SocketCanBus::SocketCanBus(std::string interface) : name_(std::move(interface)) {
  const std::string hint = "; on a kernel without CAN, see docs/hardware.md";
  if (name_.empty() || name_.size() >= IFNAMSIZ)
    throw std::runtime_error("CAN interface name '" + name_ + "' is empty or longer than " +
                             std::to_string(IFNAMSIZ - 1) + " characters");
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0)
    throw std::runtime_error("this kernel has no SocketCAN support (socket(AF_CAN, CAN_RAW) failed: " +
                             errnoText() + "): load the modules (modprobe can_raw; modprobe vcan for a virtual bus)" +
                             hint);
  const unsigned index = if_nametoindex(name_.c_str());
  if (index == 0) {
    ::close(fd_);
    throw std::runtime_error("CAN interface " + name_ + " does not exist (ip link show " + name_ +
                             "; for a virtual bus: ip link add dev " + name_ + " type vcan)" + hint);
  }
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, name_.c_str(), IFNAMSIZ - 1);
  if (::ioctl(fd_, SIOCGIFFLAGS, &ifr) == 0 && !(ifr.ifr_flags & IFF_UP)) {
    ::close(fd_);
    throw std::runtime_error("CAN interface " + name_ + " is down: bring it up with 'ip link set " + name_ +
                             " up type can bitrate 1000000' (vcan: 'ip link set up " + name_ + "')");
  }
  const can_err_mask_t errors = CAN_ERR_MASK;
  ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors);
  const int on = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    const std::string why = errnoText();
    ::close(fd_);
    throw std::runtime_error("cannot bind a CAN_RAW socket to " + name_ + ": " + why + " (is it a CAN interface?)");
  }
}

SocketCanBus::~SocketCanBus() {
  if (fd_ >= 0) ::close(fd_);
}

bool SocketCanBus::send(const CanFrame& frame) {
  can_frame raw{};
  raw.can_id = frame.extended ? ((frame.id & CAN_EFF_MASK) | CAN_EFF_FLAG) : (frame.id & CAN_SFF_MASK);
  if (frame.rtr) raw.can_id |= CAN_RTR_FLAG;
  raw.can_dlc = frame.length > 8 ? 8 : frame.length;
  std::memcpy(raw.data, frame.data.data(), raw.can_dlc);
  return ::write(fd_, &raw, sizeof raw) == static_cast<ssize_t>(sizeof raw);
}

std::size_t SocketCanBus::receive(std::vector<CanFrame>& out) {
  std::size_t n = 0;
  for (int i = 0; i < kMaxFramesPerReceive; ++i) {
    can_frame raw{};
    iovec iov{&raw, sizeof raw};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timeval))];
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    const ssize_t got = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
    if (got < static_cast<ssize_t>(sizeof raw)) break;  // EAGAIN: nothing more waiting
    CanFrame f;
    if (raw.can_id & CAN_ERR_FLAG) {
      f.error = true;
      f.error_class = raw.can_id & CAN_ERR_MASK;
    }
    f.extended = (raw.can_id & CAN_EFF_FLAG) != 0;
    f.rtr = (raw.can_id & CAN_RTR_FLAG) != 0;  // the filters keep them out; the codec drops any that come
    f.id = raw.can_id & (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    f.length = raw.can_dlc > 8 ? 8 : raw.can_dlc;
    std::memcpy(f.data.data(), raw.data, f.length);
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMP) {
        timeval tv{};
        std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
        f.timestamp_us = static_cast<std::int64_t>(tv.tv_sec) * 1000000 + tv.tv_usec;
      }
    }
    out.push_back(f);
    ++n;
  }
  return n;
}

bool SocketCanBus::waitReadable(std::chrono::milliseconds timeout) {
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, static_cast<int>(timeout.count())) > 0 && (p.revents & POLLIN);
}

void SocketCanBus::setFilters(const std::vector<CanFilter>& filters) {
  std::vector<can_filter> raw;
  for (const auto& f : filters) raw.push_back(can_filter{f.id, f.mask | CAN_EFF_FLAG | CAN_RTR_FLAG});
  // An empty list (size 0) makes the socket receive no data frames at all.
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, raw.empty() ? nullptr : raw.data(),
                   static_cast<socklen_t>(raw.size() * sizeof(can_filter))) < 0)
    throw std::runtime_error("cannot set CAN id filters on " + name_ + ": " + errnoText());
}

SocketCanBuses openSocketCanBuses(const std::vector<std::string>& names) {
  SocketCanBuses opened;
  for (const auto& name : names) {
    opened.sockets.push_back(std::make_unique<SocketCanBus>(name));
    opened.by_name[name] = opened.sockets.back().get();
    opened.readable.push_back({opened.sockets.back()->fd(), POLLIN, 0});
  }
  return opened;
}

}  // namespace walknet
