// A sink's record (blocks/primitives/sink.hpp): the input word, on every
// edge it is valid.
#pragma once

#include "blocks/primitives/ops/word_format.hpp"

#include <cstdint>
#include <vector>

namespace hwsim::ops {

struct Sink : WordFormat {
  static constexpr const char* kind = "Sink";

  /// record: the words stored; in: d, valid; out: none.
  void tick(std::vector<std::uint64_t>* record, const std::uint64_t* in, std::uint64_t*) const {
    if (in[1] & 1) record->push_back(in[0]);
  }
};

} // namespace hwsim::ops
