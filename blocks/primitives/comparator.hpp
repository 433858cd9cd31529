// Cmp / CMP in the thesis figures: compares two words of one format
// (two's-complement order when signed). Combinational.
#pragma once

#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/comparator.hpp"
#include "hwsim/core/module.hpp"

namespace hwsim::blocks {

class Comparator final : public Module {
public:
  Comparator(Module& parent, std::string name, Format f)
      : Module(parent, std::move(name)), a(*this, "a", f), b(*this, "b", f), lt(*this, "lt", Format::bit()),
        eq(*this, "eq", Format::bit()), gt(*this, "gt", Format::bit()), op_{f} {
    cell(op_, op_sources());
    combinational<&ops::Comparator::eval>("eval", {a, b}, {lt, eq, gt});
  }

  In a;      // left operand
  In b;      // right operand
  Signal lt; // a < b
  Signal eq; // a = b
  Signal gt; // a > b

private:
  ops::Comparator op_;
};

} // namespace hwsim::blocks
