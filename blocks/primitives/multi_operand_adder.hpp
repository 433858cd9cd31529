// Sm with more than two operands (Fig. 2.4 sums three products in one Sm): a
// multi-operand adder on a common binary point, wrapping or saturating.
#pragma once

#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/numbered_inputs.hpp"
#include "blocks/primitives/ops/multi_operand_adder.hpp"

namespace hwsim::blocks {

class MultiOperandAdder final : public Module {
public:
  MultiOperandAdder(Module& parent, std::string name, Format fin, unsigned operands, Format fsum,
                    Overflow ovf = Overflow::wrap)
      : Module(parent, std::move(name)), sum(*this, "sum", fsum),
        in_(*this, operands, fin), op_{fin, operands, fsum, ovf} {
    detail::require_aligned(fin, fsum, "adder operand");
    if (operands < 2) throw std::invalid_argument("a multi-operand adder needs two operands or more");
    if (ovf == Overflow::error) throw std::invalid_argument("an adder wraps or saturates");
    cell(op_, op_sources());
    combinational<&ops::MultiOperandAdder::eval, 2>("eval", in_.wires(), {sum});
  }

  In& in(unsigned i) { return in_.at(i); }
  unsigned operands() const { return in_.size(); }
  Signal sum; // Σ in_i

private:
  NumberedInputs in_;
  ops::MultiOperandAdder op_;
};

} // namespace hwsim::blocks
