// CT in the thesis figures: a counter with parallel load, up/down, enable and
// synchronous clear. `tc` is the terminal count — the thesis's Kin ("end"):
// zero when counting down, all ones when counting up. Combinational from q.
#pragma once

#include "hwsim/core/module.hpp"

namespace hwsim::blocks {

class Counter final : public Module {
public:
  Counter(Module& parent, std::string name, int width)
      : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()),
        ld(*this, "ld", Format::u(width, 0)), load(*this, "load", Format::bit()),
        clr(*this, "clr", Format::bit()), en(*this, "en", Format::bit()), up(*this, "up", Format::bit()),
        q(*this, "q", Format::u(width, 0)), tc(*this, "tc", Format::bit(), 1) {
    process<&Counter::tick>(this, "tick", ProcessKind::clocked)
        .on_rise(clk).reads(ld).reads(load).reads(clr).reads(en).reads(up).reads(q).drives(q)
        .emits<&Counter::emit_tick>();
    process<&Counter::terminal>(this, "terminal").sensitive(q).sensitive(up).drives(tc).emits<&Counter::emit_terminal>();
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
  void tick() {
    if (clr.bit()) q.write(0);
    else if (load.bit()) q.write(ld.read());
    else if (en.bit()) q.write(up.bit() ? q.read() + 1 : q.read() - 1);
  }
  void terminal() { tc.write(up.bit() ? q.read() == q.format().mask() : q.read() == 0); }
  void emit_tick(Emitter& e) const {
    e.line(fmt::format("if ({}) {{", e.bit(clr)));
    e.write(q, "0");
    e.line(fmt::format("}} else if ({}) {{", e.bit(load)));
    e.write(q, e.word(ld));
    e.line(fmt::format("}} else if ({}) {{", e.bit(en)));
    e.write(q, fmt::format("{0} ? {1} + 1 : {1} - 1", e.bit(up), e.word(q)));
    e.line("}");
  }
  void emit_terminal(Emitter& e) const {
    e.write(tc, fmt::format("{} ? {} == {} : {} == 0", e.bit(up), e.word(q), Emitter::u64(q.format().mask()), e.word(q)));
  }
};

} // namespace hwsim::blocks
