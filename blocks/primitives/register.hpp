// RG / Rg in the thesis figures: a parallel register with load enable and
// synchronous clear; samples d on the rising clock edge.
#pragma once

#include "hwsim/core/module.hpp"

namespace hwsim::blocks {

class Register final : public Module {
public:
  Register(Module& parent, std::string name, Format f)
      : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()), d(*this, "d", f),
        en(*this, "en", Format::bit()), clr(*this, "clr", Format::bit()), q(*this, "q", f) {
    process<&Register::tick>(this, "tick", ProcessKind::clocked).on_rise(clk).reads(d).reads(en).reads(clr).drives(q)
        .emits<&Register::emit_tick>();
  }

  In clk;   // clock
  In d;     // data in
  In en;    // load d on the edge
  In clr;   // synchronous clear, wins over en
  Signal q; // stored word

private:
  void tick() {
    if (clr.bit()) q.write(0);
    else if (en.bit()) q.write(d.read());
  }
  void emit_tick(Emitter& e) const {
    e.line(fmt::format("if ({}) {{", e.bit(clr)));
    e.write(q, "0");
    e.line(fmt::format("}} else if ({}) {{", e.bit(en)));
    e.write(q, e.word(d));
    e.line("}");
  }
};

} // namespace hwsim::blocks
