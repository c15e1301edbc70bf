#pragma once
// The six legs and who their neighbours are (Cruse et al. 1998, Fig. 2a: rules act
// between ipsilateral neighbours and between the two legs of a segment).

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace walknet {

// Numbering matches leg_sensor_t.leg etc.: left side 0..2 front to hind, right side 3..5.
enum class LegId : int { L1 = 0, L2 = 1, L3 = 2, R1 = 3, R2 = 4, R3 = 5 };

inline constexpr int kLegCount = 6;
inline constexpr std::array<LegId, kLegCount> kAllLegs = {LegId::L1, LegId::L2, LegId::L3,
                                                          LegId::R1, LegId::R2, LegId::R3};

enum class Side { Left, Right };
// Segment: 0 front (pro-), 1 middle (meso-), 2 hind (metathorax).
inline constexpr int kFront = 0, kMiddle = 1, kHind = 2;

constexpr int index(LegId leg) { return static_cast<int>(leg); }
constexpr Side side(LegId leg) { return index(leg) < 3 ? Side::Left : Side::Right; }
constexpr int segment(LegId leg) { return index(leg) % 3; }
// +1 on the left, -1 on the right: the sign that mirrors a left-side quantity.
constexpr double sideSign(LegId leg) { return side(leg) == Side::Left ? 1.0 : -1.0; }
constexpr LegId legAt(Side s, int seg) { return static_cast<LegId>((s == Side::Left ? 0 : 3) + seg); }

inline std::string_view name(LegId leg) {
  static constexpr std::array<std::string_view, kLegCount> names = {"L1", "L2", "L3",
                                                                    "R1", "R2", "R3"};
  return names[index(leg)];
}

inline std::optional<LegId> parseLeg(std::string_view text) {
  for (LegId leg : kAllLegs)
    if (name(leg) == text) return leg;
  return std::nullopt;
}

inline LegId legFromIndex(int i) {
  if (i < 0 || i >= kLegCount)
    throw std::out_of_range("leg index " + std::to_string(i) + " is not in 0..5");
  return static_cast<LegId>(i);
}

// The next leg towards the head on the same side (receiver of rules 1 and 2), if any.
constexpr std::optional<LegId> rostral(LegId leg) {
  if (segment(leg) == kFront) return std::nullopt;
  return legAt(side(leg), segment(leg) - 1);
}
// The next leg towards the tail on the same side (receiver of rules 3 and 4), if any.
constexpr std::optional<LegId> caudal(LegId leg) {
  if (segment(leg) == kHind) return std::nullopt;
  return legAt(side(leg), segment(leg) + 1);
}
// The other leg of the same segment.
constexpr LegId contralateral(LegId leg) {
  return legAt(side(leg) == Side::Left ? Side::Right : Side::Left, segment(leg));
}

}  // namespace walknet
