// The inputs in0 … in(n − 1) of a block that has as many as it was built
// with (a multiplexer's channels, a multi-operand adder's operands).
#pragma once

#include "hwsim/core/module.hpp"

#include <memory>
#include <string>
#include <vector>

namespace hwsim::blocks {

class NumberedInputs {
public:
  /// `n` inputs of format `f`, ports of `owner`.
  NumberedInputs(Module& owner, unsigned n, Format f) {
    for (unsigned i = 0; i < n; ++i) in_.push_back(std::make_unique<In>(owner, "in" + std::to_string(i), f));
  }

  In& at(unsigned i) { return *in_.at(i); }
  unsigned size() const { return static_cast<unsigned>(in_.size()); }
  /// `first` followed by in0 … in(n − 1): the words of the block's call.
  std::vector<Wire> wires(std::vector<Wire> first = {}) const {
    for (const auto& in : in_) first.emplace_back(*in);
    return first;
  }

private:
  std::vector<std::unique_ptr<In>> in_;
};

} // namespace hwsim::blocks
