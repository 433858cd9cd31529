// CT's words (blocks/primitives/counter.hpp): cleared, loaded, or counted up
// or down through the wrap on the edge; the terminal count Kin from q.
#pragma once

#include "hwsim/fixed/format.hpp"

#include <cstdint>

namespace hwsim::ops {

struct Counter {
  static constexpr const char* kind = "Counter";
  int width;
  std::uint64_t mask = Format::u(width, 0).mask(); // derived

  template <class V> constexpr void visit(V&& v) const { v("width", width); }

  /// in: ld, load, clr, en, up, q; out: q. False: it holds.
  constexpr bool tick(const std::uint64_t* in, std::uint64_t* out) const {
    if (!((in[2] | in[1] | in[3]) & 1)) return false;
    const std::uint64_t q = in[5];
    out[0] = in[2] & 1 ? 0 : in[1] & 1 ? in[0] : (in[4] & 1 ? q + 1 : q - 1) & mask;
    return true;
  }
  /// in: q, up; out: tc (q all ones counting up, zero counting down).
  constexpr void terminal(const std::uint64_t* in, std::uint64_t* out) const {
    out[0] = in[1] & 1 ? in[0] == mask : in[0] == 0;
  }
};

} // namespace hwsim::ops
