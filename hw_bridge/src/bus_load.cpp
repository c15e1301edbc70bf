#include "walknet/hw_bridge/bus_load.hpp"

namespace walknet {

int canFrameBits(int data_bytes, bool worst_case_stuffing) {
  const int bits = 44 + 8 * data_bytes + 3;
  const int stuffable = 34 + 8 * data_bytes;
  return worst_case_stuffing ? bits + (stuffable - 1) / 4 : bits;
}

std::vector<BusLoad> busLoad(const JointMap& map, double rate, double bitrate, int reply_bytes) {
  std::vector<BusLoad> out;
  for (const auto& name : map.buses()) {
    BusLoad b;
    b.bus = name;
    for (const auto& j : map.joints) b.motors += j.bus == name ? 1 : 0;
    const double per_cycle = b.motors * double(canFrameBits(8, false) + canFrameBits(reply_bytes, false));
    const double worst = b.motors * double(canFrameBits(8, true) + canFrameBits(reply_bytes, true));
    b.bits_per_second = per_cycle * rate;
    b.load = b.bits_per_second / bitrate;
    b.worst_case_load = worst * rate / bitrate;
    out.push_back(b);
  }
  return out;
}

}  // namespace walknet
