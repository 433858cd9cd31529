// MUL / ⊗ in the thesis figures: forms the full product of two words and
// requantises it to the output format with explicit rounding and overflow;
// optionally pipelined (latency registers after the product).
#pragma once

#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/multiplier.hpp"
#include "hwsim/core/module.hpp"

#include <stdexcept>
#include <vector>

namespace hwsim::blocks {

class Multiplier final : public Module {
public:
  /// `latency` 0 is combinational (clk may then be left tied); each further
  /// stage adds one register clocked by clk.
  Multiplier(Module& parent, std::string name, Format fa, Format fb, Format fp, Quant quant = Quant::round_half_even,
             Overflow ovf = Overflow::saturate, unsigned latency = 0)
      : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()), a(*this, "a", fa), b(*this, "b", fb),
        p(*this, "p", fp), stages_(latency, 0), op_{fa, fb, fp, quant, ovf, latency} {
    if (ovf == Overflow::error) throw std::invalid_argument("a multiplier wraps or saturates");
    if (fa.width + fb.width > 120) throw std::invalid_argument("multiplier operands wider than 120 bits together");
    cell(op_, op_sources());
    if (latency == 0) combinational<&ops::Multiplier::eval>("eval", {a, b}, {p});
    else clocked<&ops::Multiplier::tick>("tick", clk, {a, b}, {p}, state("stages", stages_));
  }

  In clk;   // clock of the pipeline registers (unused when latency is 0)
  In a;     // multiplicand
  In b;     // multiplier
  Signal p; // product, requantised
  unsigned latency() const { return static_cast<unsigned>(stages_.size()); }

private:
  std::vector<std::uint64_t> stages_;
  ops::Multiplier op_;
};

} // namespace hwsim::blocks
