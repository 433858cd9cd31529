// BK, the key block: passes its input when open, otherwise outputs zero
// (Figs. 2.11, 3.6). Combinational.
#pragma once

#include "hwsim/core/module.hpp"

namespace hwsim::blocks {

class KeyBlock final : public Module {
public:
  KeyBlock(Module& parent, std::string name, Format f)
      : Module(parent, std::move(name)), d(*this, "d", f), open(*this, "open", Format::bit()),
        y(*this, "y", f) {
    process<&KeyBlock::eval>(this, "eval").sensitive(d).sensitive(open).drives(y).emits<&KeyBlock::emit_eval>();
  }

  In d;     // word to gate
  In open;  // 1: pass d, 0: output zero
  Signal y; // d or 0

private:
  void eval() { y.write(open.bit() ? d.read() : 0); }
  void emit_eval(Emitter& e) const { e.write(y, fmt::format("{} ? {} : 0", e.bit(open), e.word(d))); }
};

} // namespace hwsim::blocks
