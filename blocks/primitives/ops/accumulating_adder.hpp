// PSm's words (blocks/primitives/accumulating_adder.hpp): on the edge,
// cleared, loaded, or q ± d (subtraction as the hardware's: d inverted, the
// carry-in P at 1), wrapped or saturated; the sign and the carry out of the
// last accumulation. Idle, everything holds.
#pragma once

#include "blocks/primitives/ops/adder.hpp"

#include <cstdint>

namespace hwsim::ops {

struct AccumulatingAdder {
  static constexpr const char* kind = "AccumulatingAdder";
  Format f, fd, fl; // the accumulator's, the addend's and the load value's (same binary point, no wider)
  Overflow ovf;     // wrap or saturate
  // Derived: as the adder's.
  bool fits = f.width <= 62;
  std::uint64_t mask = f.mask();
  Requantizer clamp{f.frac, f, Quant::truncate, Overflow::saturate, f.width + 1};

  template <class V> constexpr void visit(V&& v) const {
    v("f", f);
    v("fd", fd);
    v("fl", fl);
    v("ovf", ovf);
  }

  /// in: d, ld, load, clr, en, sub, q, co; out: co, q, sign. False: it
  /// holds.
  constexpr bool tick(const std::uint64_t* in, std::uint64_t* out) const {
    if (!((in[3] | in[2] | in[4]) & 1)) return false;
    const std::uint64_t q = in[6];
    std::uint64_t next = q, co = in[7];
    if (in[3] & 1) {
      next = co = 0;
    } else if (in[2] & 1) {
      next = f.bits_of(fl.raw(in[1]));
      co = 0;
    } else {
      const bool s = in[5] & 1;
      if (fits) {
        const std::int64_t rd = fd.raw64(in[0]);
        const std::uint64_t ed = (s ? ~static_cast<std::uint64_t>(rd) : static_cast<std::uint64_t>(rd)) & mask;
        const std::uint64_t full = q + ed + s;
        next = full & mask;
        if (ovf == Overflow::saturate) {
          const std::int64_t exact = f.raw64(q) + (s ? -rd : rd);
          next = clamp.fast() ? clamp(exact) : clamp.general(exact);
        }
        co = (full >> f.width) & 1;
      } else {
        const AddBits r = add_bits(q, f.bits_of(fd.raw(in[0])), s, s, f.width);
        next = r.sum;
        if (ovf == Overflow::saturate) next = clamp.general(f.raw(q) + (s ? -fd.raw(in[0]) : fd.raw(in[0])));
        co = r.carry;
      }
    }
    out[0] = co;
    out[1] = next;
    out[2] = (next >> (f.width - 1)) & 1;
    return true;
  }
};

} // namespace hwsim::ops
