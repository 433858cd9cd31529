// BVN, Fig. 4.10's vector-H block (blok vyznachennia vektora H): L per pixel
// by forward differences (LA += ΔL; L constant for a directional light),
// normalised (NORML); H = (L + V)/|L + V| (SmH, NORMH). Normal path only.
#pragma once

#include "blocks/figures/ch2/baseline_norm.hpp"
#include "blocks/figures/device.hpp"
#include "blocks/figures/trio.hpp"
#include "blocks/primitives/accumulating_adder.hpp"
#include "blocks/primitives/adder.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/wired_shift.hpp"

namespace hwsim::figures::subsystem {

class VectorH final : public Module {
public:
  /// `la`, `dl`: L at pixel 0 and its step (the host's buses, s3.(F+10));
  /// `load`: LA ← L at pixel 0; `v`: toward the viewer (s2.F).
  VectorH(Module& parent, std::string name, const Signal& clk, Signals3 la, Signals3 dl, const Signal& load, Signals3 v,
          int frac);
  /// LA steps by ΔL on each pixel of the stream (its strobe, bound by Fig. 4.10).
  void step_on(const Signal& vs);
  const Signal& l(std::size_t i) const { return norml.n(i); }
  const Signal& h(std::size_t i) const { return normh.n(i); }

  blocks::Constant zero;              // tie-off 0
  Trio<blocks::AccumulatingAdder> la; // LA: L(t), unnormalised, += ΔL a pixel
  Trio<blocks::WiredShift> lt;        // LT: LA cut to F + 4 fraction bits for NORML
  Normaliser norml;                   // NORML: L = LA/|LA|
  Trio<blocks::Adder> smh;            // SmH: L + V
  Normaliser normh;                   // NORMH: H = (L + V)/|L + V|
};

} // namespace hwsim::figures::subsystem
