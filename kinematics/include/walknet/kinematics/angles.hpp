#pragma once
// Angles: pi, degrees and the wrap into [-pi, pi], once for every component.

#include <cmath>

namespace walknet {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadToDeg = 180.0 / kPi;
inline constexpr double kDegToRad = kPi / 180.0;

// `a` as the same direction in [-pi, pi]. By atan2 of its sine and cosine rather than
// std::remainder: the joint angles and headings of the world and the kinematics were
// computed so from the start, and a different rounding would change every run's numbers.
inline double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace walknet
