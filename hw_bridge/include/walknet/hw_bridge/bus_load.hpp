#pragma once
// Bus-load arithmetic for classic CAN (docs/hardware.md, "Bus load"). A data frame with an
// 11-bit id and n data bytes is 44 + 8n bits (SOF 1, id 11, RTR 1, IDE 1, r0 1, DLC 4,
// data 8n, CRC 15, CRC delimiter 1, ACK 2, EOF 7) plus 3 bits of interframe space; bit
// stuffing adds at most one bit per 4 of the 34 + 8n bits from SOF to the CRC.

#include <string>
#include <vector>

#include "walknet/actuator/joint_map.hpp"

namespace walknet {

int canFrameBits(int data_bytes, bool worst_case_stuffing);

struct BusLoad {
  std::string bus;
  int motors = 0;
  double bits_per_second = 0.0;   // command + reply per motor per cycle
  double load = 0.0;              // fraction of the bitrate, nominal (no stuffing)
  double worst_case_load = 0.0;   // with worst-case bit stuffing
};

// Per bus of `map`, at `rate` cycles per second and `bitrate` bit/s, with 8-byte commands
// and `reply_bytes`-byte replies.
std::vector<BusLoad> busLoad(const JointMap& map, double rate, double bitrate, int reply_bytes = 8);

}  // namespace walknet
