// Sm of more than two operands' words (blocks/primitives/multi_operand_adder.hpp):
// the sum on a common binary point, wrapped or saturated.
#pragma once

#include "hwsim/fixed/requantize.hpp"

#include <cstdint>

namespace hwsim::ops {

struct MultiOperandAdder {
  static constexpr const char* kind = "MultiOperandAdder";
  Format fin;        // every operand's (the sum's binary point, no wider)
  unsigned operands; // two or more
  Format sum;
  Overflow ovf; // wrap or saturate
  // Derived: |Σ| < operands · 2^(fin.width − 1) ≤ 2^(fin.width + log_n − 1);
  // in 64 bits when that and the sum leave room.
  int log_n = [](unsigned n) {
    int k = 0;
    while ((1u << k) < n) ++k;
    return k;
  }(operands);
  bool fast = sum.width <= 62 && fin.width + log_n <= 62;
  std::uint64_t mask = sum.mask();
  Requantizer clamp{sum.frac, sum, Quant::truncate, Overflow::saturate, fin.width + log_n};

  template <class V> constexpr void visit(V&& v) const {
    v("fin", fin);
    v("operands", operands);
    v("sum", sum);
    v("ovf", ovf);
  }

  /// in: in0 … in(operands − 1); out: sum.
  constexpr void eval(const std::uint64_t* in, std::uint64_t* out) const {
    if (fast) {
      std::int64_t s = 0;
      for (unsigned i = 0; i < operands; ++i) s += fin.raw64(in[i]);
      out[0] = ovf == Overflow::saturate ? (clamp.fast() ? clamp(s) : clamp.general(s))
                                         : static_cast<std::uint64_t>(s) & mask;
      return;
    }
    i128 s = 0;
    for (unsigned i = 0; i < operands; ++i) s += fin.raw(in[i]);
    out[0] = ovf == Overflow::saturate ? clamp.general(s) : sum.bits_of(s);
  }
};

} // namespace hwsim::ops
