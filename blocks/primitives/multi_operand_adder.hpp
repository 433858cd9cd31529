// Sm with more than two operands (Fig. 2.4 sums three products in one Sm): a
// multi-operand adder on a common binary point, wrapping or saturating.
#pragma once

#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/ops/multi_operand_adder.hpp"

#include <memory>
#include <vector>

namespace hwsim::blocks {

class MultiOperandAdder final : public Module {
public:
  MultiOperandAdder(Module& parent, std::string name, Format fin, unsigned operands, Format fsum,
                    Overflow ovf = Overflow::wrap)
      : Module(parent, std::move(name)), sum(*this, "sum", fsum), op_{fin, operands, fsum, ovf} {
    detail::require_aligned(fin, fsum, "adder operand");
    if (operands < 2) throw std::invalid_argument("a multi-operand adder needs two operands or more");
    if (ovf == Overflow::error) throw std::invalid_argument("an adder wraps or saturates");
    std::vector<Wire> words;
    for (unsigned i = 0; i < operands; ++i) {
      in_.push_back(std::make_unique<In>(*this, "in" + std::to_string(i), fin));
      words.emplace_back(*in_.back());
    }
    cell(op_, op_sources());
    combinational<&ops::MultiOperandAdder::eval, 2>("eval", words, {sum});
  }

  In& in(unsigned i) { return *in_.at(i); }
  unsigned operands() const { return static_cast<unsigned>(in_.size()); }
  Signal sum; // Σ in_i

private:
  std::vector<std::unique_ptr<In>> in_;
  ops::MultiOperandAdder op_;
};

} // namespace hwsim::blocks
