// BVDS, Fig. 4.10's diffuse-component block (dyfuznoi skladovoi):
// max(0, N·L)·kd·I_d per channel, N·L by Fig. 2.4 (the normal path) or by
// Fig. 3.5's recurrence (the angular method).
#pragma once

#include "blocks/figures/ch2/fig2_4.hpp"
#include "blocks/figures/ch3/fig3_5.hpp"
#include "blocks/figures/trio.hpp"
#include "blocks/primitives/comparator.hpp"
#include "blocks/primitives/constant.hpp"
#include "blocks/primitives/multiplexer.hpp"
#include "blocks/primitives/multiplier.hpp"

#include <memory>

namespace hwsim::figures::subsystem {

class Diffuse final : public Module {
public:
  /// The normal path: N·L of BVNT's `n` and BVN's `l` (Fig. 2.4); the
  /// angular method (`angular`): Fig. 3.5 started by `np_start`. `kd`: the
  /// kd·I_d pins.
  Diffuse(Module& parent, std::string name, const Signal& clk, bool angular, Signals3 n, Signals3 l,
          const Signal& np_start, const Fig3_5::Config& recurrence, Signals3 kd, int frac);
  /// N·L of this clock.
  const Signal& ndotl() const { return f35 ? f35->fb.d.signal() : dot->dot(); }

  std::unique_ptr<Fig2_4> dot;                   // DOTNL: N·L (normal path)
  std::unique_ptr<Fig3_5> f35;                   // fig3_5: N·L by the recurrence (angular)
  std::unique_ptr<blocks::Constant> z;           // the 0 word
  std::unique_ptr<blocks::Comparator> cmp;       // CMP: N·L < 0
  std::unique_ptr<blocks::Multiplexer> cl;       // CL: max(0, N·L)
  std::unique_ptr<Trio<blocks::Multiplier>> mul; // MUL: max(0, N·L)·kd·I_d, R G B
};

} // namespace hwsim::figures::subsystem
