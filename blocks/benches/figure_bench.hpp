// What a figure's bench says by its type alone, written once: its Info (a
// static function, so that the catalogue lists benches without building
// them) and its device's sequencer, where the device `dev` has one. A
// bench derives from FigureBench<itself> (or <itself, a shared bench>), or
// from PinBench (pin_bench.hpp) when its ports are its device's pins, and
// states only its ports, loading, outputs and reference; the parameters in
// force are what its constructor's ParamReader read (Bench::attach).
#pragma once

#include "blocks/benches/bench.hpp"

namespace hwsim::schematics {

template <class Self, class Base = Bench>
class FigureBench : public Base {
public:
  const Info& info() const final { return Self::static_info(); }
  microcode::Sequencer* sequencer() override {
    if constexpr (requires(Self& s) { s.dev.seq; })
      return &static_cast<Self*>(this)->dev.seq;
    else
      return Base::sequencer();
  }

protected:
  using Base::Base;
};

} // namespace hwsim::schematics
