// Mx / MS in the thesis figures: an N-channel multiplexer. A select value
// with no channel outputs zero (defined, not garbage).
#pragma once

#include "hwsim/core/module.hpp"

#include <memory>
#include <stdexcept>
#include <vector>

namespace hwsim::blocks {

class Multiplexer final : public Module {
public:
  Multiplexer(Module& parent, std::string name, Format f, unsigned channels)
      : Module(parent, std::move(name)), sel(*this, "sel", Format::u(select_width(channels), 0)),
        y(*this, "y", f) {
    auto& p = process<&Multiplexer::eval>(this, "eval");
    for (unsigned i = 0; i < channels; ++i) {
      in_.push_back(std::make_unique<In>(*this, "in" + std::to_string(i), f));
      p.sensitive(*in_.back());
    }
    p.sensitive(sel).drives(y).emits<&Multiplexer::emit_eval>();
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
  void eval() {
    const std::uint64_t s = sel.read();
    y.write(s < in_.size() ? in_[s]->read() : 0);
  }
  void emit_eval(Emitter& e) const {
    const std::string s = e.local();
    e.line(fmt::format("const u64 {} = {};", s, e.word(sel)));
    std::string x;
    for (std::size_t i = 0; i < in_.size(); ++i) x += fmt::format("{} == {} ? {} : ", s, i, e.word(*in_[i]));
    e.write(y, x + "0");
  }
  std::vector<std::unique_ptr<In>> in_;
};

} // namespace hwsim::blocks
