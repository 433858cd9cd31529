// Cmp's words (blocks/primitives/comparator.hpp): a against b, in two's-
// complement order when signed.
#pragma once

#include "hwsim/fixed/format.hpp"

#include <cstdint>

namespace hwsim::ops {

struct Comparator {
  static constexpr const char* kind = "Comparator";
  Format f; // both operands'
  // Derived: words that fit int64 (narrower than 64 bits, or signed).
  bool fast = f.width < 64 || f.is_signed;

  template <class V> constexpr void visit(V&& v) const { v("f", f); }

  /// in: a, b; out: lt, eq, gt.
  constexpr void eval(const std::uint64_t* in, std::uint64_t* out) const {
    if (fast) {
      const std::int64_t x = f.raw64(in[0]), y = f.raw64(in[1]);
      out[0] = x<y, out[1] = x == y, out[2] = x> y;
      return;
    }
    const i128 x = f.raw(in[0]), y = f.raw(in[1]);
    out[0] = x<y, out[1] = x == y, out[2] = x> y;
  }
};

} // namespace hwsim::ops
