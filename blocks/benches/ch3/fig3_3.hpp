// The bench of Fig. 3.3: x in, arccos x against std::acos, the thesis's
// Table 3.1 or the fitted coefficients.
#pragma once

#include "blocks/benches/pin_bench.hpp"
#include "blocks/figures/ch3/fig3_3.hpp"

namespace hwsim::schematics {

class Fig3_3Bench final : public PinBench<Fig3_3Bench> {
public:
  Fig3_3Bench(Simulator& sim, ParamReader r);
  static const Info& static_info();
  std::vector<Pin> pins() const;
  Values reference(const Values& in) const override;
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override {
    return {"coeffs", {"thesis", "fitted"}};
  }

  figures::Fig3_3 dev;
};

} // namespace hwsim::schematics
