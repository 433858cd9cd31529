// Mx / MS in the thesis figures: an N-channel multiplexer. A select value
// with no channel outputs zero (defined, not garbage).
#pragma once

#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/multiplexer.hpp"
#include "hwsim/core/module.hpp"

#include <memory>
#include <stdexcept>
#include <vector>

namespace hwsim::blocks {

class Multiplexer final : public Module {
public:
  Multiplexer(Module& parent, std::string name, Format f, unsigned channels)
      : Module(parent, std::move(name)), sel(*this, "sel", Format::u(select_width(channels), 0)),
        y(*this, "y", f), op_{f, channels} {
    std::vector<Wire> words{sel};
    for (unsigned i = 0; i < channels; ++i) {
      in_.push_back(std::make_unique<In>(*this, "in" + std::to_string(i), f));
      words.emplace_back(*in_.back());
    }
    cell(op_, op_sources());
    combinational<&ops::Multiplexer::eval, 2>("eval", words, {y});
  }

  /// Channel i's input port.
  In& in(unsigned i) { return *in_.at(i); }
  unsigned channels() const { return static_cast<unsigned>(in_.size()); }
  static int select_width(unsigned channels) {
    if (channels < 2) throw std::invalid_argument("a multiplexer needs at least two channels");
    int w = 0;
    while ((1u << w) < channels) ++w;
    return w;
  }

  In sel;   // channel number
  Signal y; // the selected channel

private:
  std::vector<std::unique_ptr<In>> in_;
  ops::Multiplexer op_;
};

} // namespace hwsim::blocks
