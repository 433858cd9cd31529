// The bench of Fig. 2.8: N_l, N_p, N_c in, G, P, Q against the printed
// formulas in double.
#pragma once

#include "blocks/benches/pin_bench.hpp"
#include "blocks/figures/ch2/fig2_8.hpp"

namespace hwsim::schematics {

class Fig2_8Bench final : public DevicePinBench<Fig2_8Bench, figures::Fig2_8, int> {
public:
  using PinBench::PinBench;
  /// The device's fraction bits F: parameter frac_bits.
  static int config(ParamReader& r) { return r.whole("frac_bits", 16, 4, 30); }
  static constexpr About about{"fig2_8", "Fig. 2.8",
                               "G, P, Q of quadratic interpolation from N_l, N_p, N_c (adders only)"};
  std::vector<Pin> pins() const;
  Values reference(const Values& in) const override;
};

} // namespace hwsim::schematics
