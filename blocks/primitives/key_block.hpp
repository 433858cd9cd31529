// BK, the key block: passes its input when open, otherwise outputs zero
// (Figs. 2.11, 3.6). Combinational.
#pragma once

#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/key_block.hpp"
#include "hwsim/core/module.hpp"

namespace hwsim::blocks {

class KeyBlock final : public Module {
public:
  KeyBlock(Module& parent, std::string name, Format f)
      : Module(parent, std::move(name)), d(*this, "d", f), open(*this, "open", Format::bit()),
        y(*this, "y", f), op_{f} {
    cell(op_, op_sources());
    combinational<&ops::KeyBlock::eval>("eval", {d, open}, {y});
  }

  In d;     // word to gate
  In open;  // 1: pass d, 0: output zero
  Signal y; // d or 0

private:
  ops::KeyBlock op_;
};

} // namespace hwsim::blocks
