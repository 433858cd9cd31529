// The bench of Fig. 2.4: a and b in, a·b against the exact dot product, and a
// warning where the sum saturates (non-unit inputs whose products add past ±2).
#pragma once

#include "blocks/benches/pin_bench.hpp"
#include "blocks/figures/ch2/fig2_4.hpp"

namespace hwsim::schematics {

class Fig2_4Bench final : public PinBench<Fig2_4Bench> {
public:
  Fig2_4Bench(Simulator& sim, ParamReader r);
  static const Info& static_info();
  std::vector<Pin> pins() const;
  Values reference(const Values& in) const override;
  std::vector<std::string> domain_warnings(const Values& in) const override;

  figures::Fig2_4 dev;
};

} // namespace hwsim::schematics
