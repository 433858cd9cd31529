// A wired constant's word (blocks/primitives/constant.hpp).
#pragma once

#include "hwsim/fixed/format.hpp"

#include <cstdint>

namespace hwsim::ops {

struct Constant {
  static constexpr const char* kind = "Constant";
  Format f;
  std::uint64_t bits; // masked to f's width

  template <class V> constexpr void visit(V&& v) const {
    v("f", f);
    v("bits", bits);
  }

  /// in: none; out: y.
  constexpr void drive(const std::uint64_t*, std::uint64_t* out) const { out[0] = bits; }
};

} // namespace hwsim::ops
