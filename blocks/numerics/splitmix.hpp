// SplitMix64 (Steele, Lea and Flood, 2014), the one seeded generator of the
// project: sweeps draw their points from it, the bench its stimulus (and
// every peer program the same words), the tests their random words. Written
// out rather than taken from <random> so the sequence is the same on every
// platform and standard library; no dependency but <cstdint>, so the
// standalone peer programs include it as it is.
#pragma once

#include <cstdint>

namespace hwsim::numerics {

struct SplitMix64 {
  std::uint64_t state;
  explicit SplitMix64(std::uint64_t seed) : state(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  /// Uniform in [lo, hi]: the top 53 bits of a draw as a fraction of 1.
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1p-53; }
};

} // namespace hwsim::numerics
