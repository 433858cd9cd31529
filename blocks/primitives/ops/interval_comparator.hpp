// Cmp in Fig. 3.3's words (blocks/primitives/interval_comparator.hpp): the
// number of boundaries ≤ |x|, with x's sign as the code's top bit.
#pragma once

#include "hwsim/fixed/format.hpp"

#include <cstdint>
#include <span>

namespace hwsim::ops {

struct IntervalComparator {
  static constexpr const char* kind = "IntervalComparator";
  Format f;                     // x's
  std::span<const i128> bounds; // ascending raw words of f, all positive
  // Derived: the code's top bit (the index's width), and whether |x| and
  // every bound fit 64 bits.
  int top = [](std::size_t n) {
    int w = 1;
    while ((std::size_t{1} << w) < n + 1) ++w;
    return w;
  }(bounds.size());
  bool fast = [](Format x, std::span<const i128> b) {
    for (const i128 v : b)
      if (v > (i128)1 << 62) return false;
    return x.width <= 62;
  }(f, bounds);

  template <class V> constexpr void visit(V&& v) const {
    v("f", f);
    v("bounds", bounds);
  }

  /// in: x; out: code, neg.
  constexpr void eval(const std::uint64_t* in, std::uint64_t* out) const {
    std::uint64_t idx = 0;
    bool n;
    if (fast) {
      const std::int64_t v = f.raw64(in[0]), mag = v < 0 ? -v : v;
      n = v < 0;
      for (const i128 b : bounds) idx += mag >= static_cast<std::int64_t>(b);
    } else {
      const i128 v = f.raw(in[0]), mag = v < 0 ? -v : v;
      n = v < 0;
      for (const i128 b : bounds) idx += mag >= b;
    }
    out[0] = (std::uint64_t{n} << top) | idx;
    out[1] = n;
  }
};

} // namespace hwsim::ops
