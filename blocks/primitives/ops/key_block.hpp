// BK's words (blocks/primitives/key_block.hpp): d when open, else zero.
#pragma once

#include "blocks/primitives/ops/word_format.hpp"

#include <cstdint>

namespace hwsim::ops {

struct KeyBlock : WordFormat {
  static constexpr const char* kind = "KeyBlock";

  /// in: d, open; out: y.
  constexpr void eval(const std::uint64_t* in, std::uint64_t* out) const { out[0] = in[1] & 1 ? in[0] : 0; }
};

} // namespace hwsim::ops
