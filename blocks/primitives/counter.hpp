// CT in the thesis figures: a counter with parallel load, up/down, enable and
// synchronous clear. `tc` is the terminal count — the thesis's Kin ("end"):
// zero when counting down, all ones when counting up. Combinational from q.
#pragma once

#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/counter.hpp"
#include "hwsim/core/module.hpp"

namespace hwsim::blocks {

class Counter final : public Module {
public:
  Counter(Module& parent, std::string name, int width)
      : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()), ld(*this, "ld", Format::u(width, 0)),
        load(*this, "load", Format::bit()), clr(*this, "clr", Format::bit()), en(*this, "en", Format::bit()),
        up(*this, "up", Format::bit()), q(*this, "q", Format::u(width, 0)),
        tc(*this, "tc", Format::bit(), 1), op_{width} {
    cell(op_, op_sources());
    clocked<&ops::Counter::tick>("tick", clk, {ld, load, clr, en, up, q}, {q});
    combinational<&ops::Counter::terminal>("terminal", {q, up}, {tc});
  }

  In clk;    // clock
  In ld;     // parallel-load value
  In load;   // q <- ld (wins over en)
  In clr;    // q <- 0 (wins over load)
  In en;     // count on the edge
  In up;     // 1: count up, 0: count down (wrapping)
  Signal q;  // count
  Signal tc; // terminal count (Kin): q = 0 counting down, all ones counting up

private:
  ops::Counter op_;
};

} // namespace hwsim::blocks
