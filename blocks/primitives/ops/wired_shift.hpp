// A wired shift's words (blocks/primitives/wired_shift.hpp): x · 2^k in the
// output format, the dropped wires truncating and wrapping.
#pragma once

#include "hwsim/fixed/requantize.hpp"

#include <cstdint>

namespace hwsim::ops {

struct WiredShift {
  static constexpr const char* kind = "WiredShift";
  Format fx; // x's
  int k;
  Format fy; // y's
  // Derived.
  Requantizer rq{fx.frac - k, fy, Quant::truncate, Overflow::wrap, fx.width};

  template <class V> constexpr void visit(V&& v) const {
    v("fx", fx);
    v("k", k);
    v("fy", fy);
  }

  /// in: x; out: y.
  constexpr void eval(const std::uint64_t* in, std::uint64_t* out) const {
    out[0] = rq.fast() ? rq(fx.raw64(in[0])) : rq.general(fx.raw(in[0]));
  }
};

} // namespace hwsim::ops
