// Mx's words (blocks/primitives/multiplexer.hpp): the selected channel, zero
// for a select past the last.
#pragma once

#include "hwsim/fixed/format.hpp"

#include <cstdint>

namespace hwsim::ops {

struct Multiplexer {
  static constexpr const char* kind = "Multiplexer";
  static constexpr const char* header = "blocks/primitives/ops/multiplexer.hpp";
  Format f; // every channel's
  unsigned channels;

  template <class V> constexpr void visit(V&& v) const {
    v("f", f);
    v("channels", channels);
  }

  /// in: sel, in0 … in(channels − 1); out: y.
  constexpr void eval(const std::uint64_t* in, std::uint64_t* out) const {
    const std::uint64_t s = in[0];
    out[0] = s < channels ? in[1 + s] : 0;
  }
};

} // namespace hwsim::ops
