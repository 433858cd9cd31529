// The bench of Fig. 2.8: N_l, N_p, N_c in, G, P, Q against the printed
// formulas in double.
#pragma once

#include "blocks/benches/pin_bench.hpp"
#include "blocks/figures/ch2/fig2_8.hpp"

namespace hwsim::schematics {

class Fig2_8Bench final : public PinBench<Fig2_8Bench> {
public:
  Fig2_8Bench(Simulator& sim, ParamReader r);
  static const Info& static_info();
  std::vector<Pin> pins() const;
  Values reference(const Values& in) const override;

  figures::Fig2_8 dev;
};

} // namespace hwsim::schematics
