// PSm in the thesis figures: an accumulating adder — an adder with its
// register in the feedback path. Subtract mode inverts the addend and holds
// the internal carry-in P at 1 (two's complement), as Fig. 3.2 describes;
// the sign and carry out of the last accumulation serve as stop conditions.
#pragma once

#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/ops/accumulating_adder.hpp"

namespace hwsim::blocks {

class AccumulatingAdder final : public Module {
public:
  /// `f` is the accumulator's format; `fd` the addend's and `fl` the load
  /// value's (same binary point, no wider).
  AccumulatingAdder(Module& parent, std::string name, Format f, Format fd, Format fl, Overflow ovf = Overflow::wrap)
      : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()), d(*this, "d", fd), ld(*this, "ld", fl),
        load(*this, "load", Format::bit()), clr(*this, "clr", Format::bit()), en(*this, "en", Format::bit()),
        sub(*this, "sub", Format::bit()), q(*this, "q", f), sign(*this, "sign", Format::bit()),
        co(*this, "co", Format::bit()), op_{f, fd, fl, ovf} {
    detail::require_aligned(fd, f, "accumulator addend");
    detail::require_aligned(fl, f, "accumulator load value");
    if (ovf == Overflow::error) throw std::invalid_argument("an accumulator wraps or saturates");
    cell(op_, op_sources());
    clocked<&ops::AccumulatingAdder::tick>("tick", clk, {d, ld, load, clr, en, sub, q, co}, {co, q, sign});
  }
  AccumulatingAdder(Module& parent, std::string name, Format f, Overflow ovf = Overflow::wrap)
      : AccumulatingAdder(parent, std::move(name), f, f, f, ovf) {}

  In clk;      // clock
  In d;        // addend
  In ld;       // parallel-load value
  In load;     // q <- ld on the edge (wins over en)
  In clr;      // q <- 0 on the edge (wins over load)
  In en;       // q <- q ± d on the edge
  In sub;      // subtract mode: q − d (inverted d, carry-in P = 1)
  Signal q;    // accumulator
  Signal sign; // top bit of q
  Signal co;   // carry out of the last accumulation

private:
  ops::AccumulatingAdder op_;
};

} // namespace hwsim::blocks
