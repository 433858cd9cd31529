// Mx's words (blocks/primitives/multiplexer.hpp): the selected channel, zero
// for a select past the last.
#pragma once

#include "hwsim/fixed/format.hpp"

#include <cstdint>

namespace hwsim::ops {

struct Multiplexer {
  static constexpr const char* kind = "Multiplexer";
  Format f; // every channel's
  unsigned channels;

  template <class V> constexpr void visit(V&& v) const {
    v("f", f);
    v("channels", channels);
  }

  /// in: sel, in0 … in(channels − 1); out: y.
  constexpr void eval(const std::uint64_t* in, std::uint64_t* out) const {
    // (A select over the constant count, not an index: compiled, the
    // words stay in registers.)
    const std::uint64_t s = in[0];
    std::uint64_t y = 0;
    for (unsigned c = 0; c < channels; ++c) y = s == c ? in[1 + c] : y;
    out[0] = y;
  }
};

} // namespace hwsim::ops
