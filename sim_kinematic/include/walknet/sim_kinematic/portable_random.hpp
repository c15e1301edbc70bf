#pragma once
// Random numbers that are the same on every platform and standard library, so that a seed
// names one terrain or one episode everywhere: std::mt19937_64 is specified bit for bit,
// the std distributions (uniform_real_distribution, normal_distribution) are not.

#include <algorithm>
#include <cstdint>
#include <random>

namespace walknet {

class PortableRandom {
 public:
  explicit PortableRandom(std::uint64_t seed) : rng_(seed) {}
  explicit PortableRandom(std::seed_seq& seed) : rng_(seed) {}

  // 53 random bits scaled into [lo, hi): only a multiplication and an addition.
  double uniform(double lo, double hi) { return lo + (hi - lo) * double(rng_() >> 11) * 0x1.0p-53; }
  bool chance(double p) { return uniform(0, 1) < p; }
  int integer(int n) { return std::min(n - 1, int(uniform(0, n))); }  // in [0, n)
  std::uint64_t bits() { return rng_(); }

 private:
  std::mt19937_64 rng_;
};

}  // namespace walknet
