// Sm's words (blocks/primitives/adder.hpp): a ± b with the hardware's
// subtraction (b inverted, a carry-in of 1), wrapped or saturated into the
// sum's format, with the carry out and the sign.
#pragma once

#include "hwsim/fixed/requantize.hpp"

#include <cstdint>

namespace hwsim::ops {

// W-bit a + (b ^ inv) + cin on extended operands, for sums wider than 62
// bits: the W-bit sum and the carry out of bit W − 1.
struct AddBits {
  std::uint64_t sum, carry;
};
constexpr AddBits add_bits(std::uint64_t a, std::uint64_t b, bool invert_b, std::uint64_t cin, int width) {
  const std::uint64_t mask = width >= 64 ? ~0ull : ((1ull << width) - 1);
  const u128 full = (u128)(a & mask) + ((invert_b ? ~b : b) & mask) + cin;
  return {(std::uint64_t)full & mask, (std::uint64_t)(full >> width) & 1};
}

struct Adder {
  static constexpr const char* kind = "Adder";
  Format a, b, sum; // a and b share the sum's binary point and are no wider
  Overflow ovf;     // wrap or saturate
  // Derived. A sum no wider than 62 bits: the extended operands, their sum
  // and the exact value (|·| < 2^(width+1)) all fit 64 bits.
  bool fits = sum.width <= 62;
  std::uint64_t mask = sum.mask();
  Requantizer clamp{sum.frac, sum, Quant::truncate, Overflow::saturate, sum.width + 1};

  template <class V> constexpr void visit(V&& v) const {
    v("a", a);
    v("b", b);
    v("sum", sum);
    v("ovf", ovf);
  }

  /// in: a, b, cin, sub; out: sum, co, sign.
  constexpr void eval(const std::uint64_t* in, std::uint64_t* out) const {
    const bool inv = in[3] & 1;
    const std::uint64_t c = in[2] & 1;
    std::uint64_t s, carry;
    if (fits) {
      const std::int64_t ra = a.raw64(in[0]), rb = b.raw64(in[1]);
      const std::uint64_t eb = inv ? ~static_cast<std::uint64_t>(rb) : static_cast<std::uint64_t>(rb);
      const std::uint64_t full = (static_cast<std::uint64_t>(ra) & mask) + (eb & mask) + c;
      s = full & mask;
      carry = (full >> sum.width) & 1;
      if (ovf == Overflow::saturate) {
        const std::int64_t exact = ra + (inv ? -rb - 1 : rb) + static_cast<std::int64_t>(c);
        s = clamp.fast() ? clamp(exact) : clamp.general(exact);
      }
    } else {
      const AddBits r = add_bits(sum.bits_of(a.raw(in[0])), sum.bits_of(b.raw(in[1])), inv, c, sum.width);
      s = r.sum;
      carry = r.carry;
      if (ovf == Overflow::saturate) s = clamp.general(a.raw(in[0]) + (inv ? -b.raw(in[1]) - 1 : b.raw(in[1])) + c);
    }
    out[0] = s;
    out[1] = carry;
    out[2] = (s >> (sum.width - 1)) & 1;
  }
};

} // namespace hwsim::ops
