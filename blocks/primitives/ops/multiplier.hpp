// MUL's words (blocks/primitives/multiplier.hpp): the full product of a and
// b requantised into p — at once, or through `latency` pipeline registers.
#pragma once

#include "hwsim/fixed/requantize.hpp"

#include <cstdint>

namespace hwsim::ops {

struct Multiplier {
  static constexpr const char* kind = "Multiplier";
  Format a, b, p;
  Quant quant;
  Overflow ovf; // wrap or saturate
  unsigned latency;
  // Derived: |a·b| < 2^(wa+wb); in 64 bits when that fits, in 128 otherwise.
  Requantizer rq{a.frac + b.frac, p, quant, ovf, a.width + b.width};

  template <class V> constexpr void visit(V&& v) const {
    v("a", a);
    v("b", b);
    v("p", p);
    v("quant", quant);
    v("ovf", ovf);
    v("latency", latency);
  }

  constexpr std::uint64_t product(std::uint64_t x, std::uint64_t y) const {
    return rq.fast() ? rq(a.raw64(x) * b.raw64(y)) : rq.general(a.raw(x) * b.raw(y));
  }
  /// in: a, b; out: p.
  constexpr void eval(const std::uint64_t* in, std::uint64_t* out) const { out[0] = product(in[0], in[1]); }
  /// stages: the pipeline (latency words, the last the output register);
  /// in: a, b; out: p.
  constexpr void tick(std::uint64_t* stages, const std::uint64_t* in, std::uint64_t* out) const {
    for (unsigned i = latency - 1; i > 0; --i) stages[i] = stages[i - 1];
    stages[0] = product(in[0], in[1]);
    out[0] = stages[latency - 1];
  }
};

} // namespace hwsim::ops
