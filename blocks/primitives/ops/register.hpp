// RG's words (blocks/primitives/register.hpp): on the edge, 0 when cleared,
// d when enabled, else what it holds.
#pragma once

#include "blocks/primitives/ops/word_format.hpp"

#include <cstdint>

namespace hwsim::ops {

struct Register : WordFormat {
  static constexpr const char* kind = "Register";

  /// in: d, en, clr, q; out: q. False: it holds.
  constexpr bool tick(const std::uint64_t* in, std::uint64_t* out) const {
    if (!((in[2] | in[1]) & 1)) return false;
    out[0] = in[2] & 1 ? 0 : in[0];
    return true;
  }
};

} // namespace hwsim::ops
