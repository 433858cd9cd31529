// What a figure's bench says by its type alone, written once: its Info (a
// static function, so that the catalogue lists benches without building
// them) and its device's sequencer, where the device `dev` has one. A
// bench derives from FigureBench<itself> (or <itself, a shared bench>) and
// states only its ports, loading, outputs, reference and parameters.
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
