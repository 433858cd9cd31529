// The bench of Fig. 2.4: a and b in, a·b against the exact dot product, and a
// warning where the sum saturates (non-unit inputs whose products add past ±2).
#pragma once

#include "blocks/benches/pin_bench.hpp"
#include "blocks/figures/ch2/fig2_4.hpp"

namespace hwsim::schematics {

class Fig2_4Bench final : public DevicePinBench<Fig2_4Bench, figures::Fig2_4, int> {
public:
  using PinBench::PinBench;
  /// The device's fraction bits F: parameter frac_bits.
  static int config(ParamReader& r) { return r.whole("frac_bits", 16, 4, 30); }
  static constexpr About about{"fig2_4", "Fig. 2.4", "dot product of two unit vectors (cos ψ)"};
  std::vector<Pin> pins() const;
  Values reference(const Values& in) const override;
  std::vector<std::string> domain_warnings(const Values& in) const override;
};

} // namespace hwsim::schematics
