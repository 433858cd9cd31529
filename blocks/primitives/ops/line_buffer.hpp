// CGB / ACC's words (blocks/primitives/line_buffer.hpp): a memory written on
// the edge, read asynchronously. Its write sequence wseq toggles on every
// write, so the read port, sensitive to it, reads again.
#pragma once

#include "hwsim/fixed/format.hpp"

#include <cstdint>

namespace hwsim::ops {

struct LineBuffer {
  static constexpr const char* kind = "LineBuffer";
  Format f;      // a word's
  int addr_bits; // the memory holds 2^addr_bits words

  template <class V> constexpr void visit(V&& v) const {
    v("f", f);
    v("addr_bits", addr_bits);
  }

  /// mem: the words; in: we, waddr, wdata, wseq; out: wseq.
  constexpr void tick(std::uint64_t* mem, const std::uint64_t* in, std::uint64_t* out) const {
    if (in[0] & 1) mem[in[1]] = in[2];
    out[0] = in[3] ^ (in[0] & 1);
  }
  /// mem: the words; in: raddr, wseq (read again when it toggles); out: rdata.
  constexpr void read(const std::uint64_t* mem, const std::uint64_t* in, std::uint64_t* out) const {
    out[0] = mem[in[0]];
  }
};

} // namespace hwsim::ops
