#pragma once
// A CAN bus as the hardware bridge sees it: classic CAN frames out, frames and error
// frames in, never blocking. SocketCanBus (socket_can_bus.hpp) talks to a real kernel
// interface, FakeCanNetwork (fake_can_bus.hpp) connects endpoints in-process for tests.
// No Linux header is needed to use this interface.

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace walknet {

// Error classes of an error frame, the bit values of <linux/can/error.h> (CAN_ERR_*),
// repeated here so that the bridge core does not depend on Linux headers.
namespace can_error {
inline constexpr std::uint32_t kTxTimeout = 0x001;
inline constexpr std::uint32_t kLostArbitration = 0x002;
inline constexpr std::uint32_t kController = 0x004;
inline constexpr std::uint32_t kProtocol = 0x008;
inline constexpr std::uint32_t kTransceiver = 0x010;
inline constexpr std::uint32_t kNoAck = 0x020;
inline constexpr std::uint32_t kBusOff = 0x040;
inline constexpr std::uint32_t kBusError = 0x080;
inline constexpr std::uint32_t kRestarted = 0x100;
// "controller problems, bus off, no ack" etc. in one line, for fault reasons.
std::string describe(std::uint32_t error_class);
}  // namespace can_error

struct CanFrame {
  std::uint32_t id = 0;                    // 11-bit (or 29-bit when extended) identifier
  bool extended = false;
  bool rtr = false;                        // a remote transmission request: no data, never a reply or a command
  bool error = false;                      // an error frame: `error_class` says what happened
  std::uint32_t error_class = 0;           // can_error::* bits, only for error frames
  std::uint8_t length = 0;                 // data length 0..8 (more is malformed: receivers drop it)
  std::array<std::uint8_t, 8> data{};
  std::int64_t timestamp_us = 0;           // receive time (wall clock) [us], 0 when unknown
};

bool operator==(const CanFrame& a, const CanFrame& b);  // id, flags, length and data only
// "123#DEADBEEF", the notation of cansend/candump; "123#R" for a remote request, error
// frames as "ERR#<class>"; a length beyond 8 shows 8 bytes and "(length N)".
std::string toString(const CanFrame& frame);

// Accept a frame when (frame.id & mask) == (id & mask), as CAN_RAW_FILTER does.
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0x7FF;
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  // The interface name, e.g. can0.
  virtual const std::string& name() const = 0;
  // Queues one frame for sending. False when it could not be queued (transmit queue full,
  // interface down): the caller counts it; sending never blocks and never throws.
  virtual bool send(const CanFrame& frame) = 0;
  // Appends every frame waiting (data frames that pass the filters, and error frames) to
  // `out`, without blocking. Returns how many were appended.
  virtual std::size_t receive(std::vector<CanFrame>& out) = 0;
  // Waits at most `timeout` until a frame can be read. True if one can.
  virtual bool waitReadable(std::chrono::milliseconds timeout) = 0;
  // Only frames matching one of `filters` are received (empty: none). Error frames are
  // always received.
  virtual void setFilters(const std::vector<CanFilter>& filters) = 0;
};

}  // namespace walknet
