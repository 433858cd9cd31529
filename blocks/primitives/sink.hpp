// The consumer of a result stream — in the subsystem, the frame buffer's
// write port: on every rising edge with `valid` high it stores its input
// word. Span schematics emit one pixel a clock into sinks, and the host reads
// them afterwards. Storage is reserved before a run (no allocation per clock).
#pragma once

#include "blocks/primitives/op_sources.hpp"
#include "blocks/primitives/ops/sink.hpp"
#include "hwsim/core/module.hpp"

#include <vector>

namespace hwsim::blocks {

class Sink final : public Module {
public:
  Sink(Module& parent, std::string name, Format f)
      : Module(parent, std::move(name)), clk(*this, "clk", Format::bit()), d(*this, "d", f),
        valid(*this, "valid", Format::bit()), op_{f} {
    cell(op_, op_sources());
    clocked<&ops::Sink::tick>("tick", clk, {d, valid}, state("record", words_, true));
  }

  In clk;   // clock
  In d;     // word to store
  In valid; // store d on this edge

  /// Empties the store and reserves room for `n` words.
  void clear(std::size_t n) {
    words_.clear();
    words_.reserve(n);
  }
  const std::vector<std::uint64_t>& words() const { return words_; }
  /// The stored words as values of the input's format.
  std::vector<double> values() const {
    std::vector<double> v;
    v.reserve(words_.size());
    for (auto w : words_) v.push_back(d.format().to_double(w));
    return v;
  }

private:
  std::vector<std::uint64_t> words_;
  ops::Sink op_;
};

} // namespace hwsim::blocks
