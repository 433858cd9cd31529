// A PROM's words (blocks/primitives/prom.hpp): the word at the address;
// past the last, zero or the last word.
#pragma once

#include "hwsim/fixed/format.hpp"

#include <cstdint>
#include <span>

namespace hwsim::ops {

struct Prom {
  static constexpr const char* kind = "Prom";
  Format faddr, fdata;
  std::span<const std::uint64_t> words; // the contents, masked to fdata's width
  bool last_word;                       // past the end: the last word (else zero)

  template <class V> constexpr void visit(V&& v) const {
    v("faddr", faddr);
    v("fdata", fdata);
    v("words", words);
    v("last_word", last_word);
  }

  /// in: addr; out: data.
  constexpr void eval(const std::uint64_t* in, std::uint64_t* out) const {
    const std::uint64_t a = in[0];
    out[0] = a < words.size() ? words[a] : last_word ? words.back() : 0;
  }
};

} // namespace hwsim::ops
