// RG / Rg in the thesis figures: a parallel register with load enable and
// synchronous clear; samples d on the rising clock edge.
#pragma once

#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/register.hpp"
#include "hwsim/core/module.hpp"

namespace hwsim::blocks {

class Register final : public Module {
public:
  Register(Module& parent, std::string name, Format f)
      : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()), d(*this, "d", f),
        en(*this, "en", Format::bit()), clr(*this, "clr", Format::bit()), q(*this, "q", f), op_{f} {
    cell(op_, op_sources());
    clocked<&ops::Register::tick>("tick", clk, {d, en, clr, q}, {q});
  }

  In clk;   // clock
  In d;     // data in
  In en;    // load d on the edge
  In clr;   // synchronous clear, wins over en
  Signal q; // stored word

private:
  ops::Register op_;
};

} // namespace hwsim::blocks
