// QX–QZ's words (blocks/primitives/half_lsb_wire.hpp): Q on a wider bus with
// a 1 wired half an output LSB below Q's lowest bit.
#pragma once

#include "hwsim/fixed/format.hpp"

#include <cstdint>

namespace hwsim::ops {

struct HalfLsbWire {
  static constexpr const char* kind = "HalfLsbWire";
  Format fx;      // Q's
  int round_frac; // the tie is 2^−(round_frac + 1): fx.frac ≤ round_frac < fy.frac
  Format fy;      // the bus's
  // Derived: the bus holds x · 2^shift + 2^half; its bits are the low ones
  // of that sum, which 64-bit arithmetic gives (a term shifted past bit 63
  // leaves none).
  int shift = fy.frac - fx.frac;
  int half = fy.frac - round_frac - 1;

  template <class V> constexpr void visit(V&& v) const {
    v("fx", fx);
    v("round_frac", round_frac);
    v("fy", fy);
  }

  /// in: x; out: y.
  constexpr void eval(const std::uint64_t* in, std::uint64_t* out) const {
    const std::uint64_t x = shift < 64 ? static_cast<std::uint64_t>(fx.raw64(in[0])) << shift : 0;
    out[0] = (x + (half < 64 ? std::uint64_t{1} << half : 0)) & fy.mask();
  }
};

} // namespace hwsim::ops
