// Mx / MS in the thesis figures: an N-channel multiplexer. A select value
// with no channel outputs zero (defined, not garbage).
#pragma once

#include "blocks/primitives/numbered_inputs.hpp"
#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/multiplexer.hpp"
#include "hwsim/core/module.hpp"

#include <stdexcept>

namespace hwsim::blocks {

class Multiplexer final : public Module {
public:
  Multiplexer(Module& parent, std::string name, Format f, unsigned channels)
      : Module(parent, std::move(name)), sel(*this, "sel", Format::u(select_width(channels), 0)), y(*this, "y", f),
        in_(*this, channels, f), op_{f, channels} {
    cell(op_, op_sources());
    combinational<&ops::Multiplexer::eval, 2>("eval", in_.wires({sel}), {y});
  }

  /// Channel i's input port.
  In& in(unsigned i) { return in_.at(i); }
  unsigned channels() const { return in_.size(); }
  static int select_width(unsigned channels) {
    if (channels < 2) throw std::invalid_argument("a multiplexer needs at least two channels");
    int w = 0;
    while ((1u << w) < channels) ++w;
    return w;
  }

  In sel;   // channel number
  Signal y; // the selected channel

private:
  NumberedInputs in_;
  ops::Multiplexer op_;
};

} // namespace hwsim::blocks
