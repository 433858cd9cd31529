// A sink's record (blocks/primitives/sink.hpp): the input word, on every
// edge it is valid.
#pragma once

#include "hwsim/fixed/format.hpp"

#include <cstdint>
#include <vector>

namespace hwsim::ops {

struct Sink {
  static constexpr const char* kind = "Sink";
  Format f; // the word's

  template <class V> constexpr void visit(V&& v) const { v("f", f); }

  /// record: the words stored; in: d, valid; out: none.
  void tick(std::vector<std::uint64_t>* record, const std::uint64_t* in, std::uint64_t*) const {
    if (in[1] & 1) record->push_back(in[0]);
  }
};

} // namespace hwsim::ops
