// The bench of Fig. 3.3: x in, arccos x against std::acos, the thesis's
// Table 3.1 or the fitted coefficients.
#pragma once

#include "blocks/benches/pin_bench.hpp"
#include "blocks/figures/ch3/fig3_3.hpp"

namespace hwsim::schematics {

class Fig3_3Bench final : public DevicePinBench<Fig3_3Bench, figures::Fig3_3> {
public:
  using PinBench::PinBench;
  /// The device's configuration from coeffs, frac_bits.
  static figures::Fig3_3::Config config(ParamReader& r);
  static constexpr About about{"fig3_3", "Fig. 3.3", "arccos x by a piecewise quadratic (Table 3.1), microcoded"};
  std::vector<Pin> pins() const;
  Values reference(const Values& in) const override;
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override {
    return {"coeffs", {"thesis", "fitted"}};
  }
};

} // namespace hwsim::schematics
