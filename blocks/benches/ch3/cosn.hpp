// The bench of `cosn`: exact cos^n γ by repeated squaring, the baseline the
// reduced-degree models are measured against.
#pragma once

#include "blocks/benches/ch3/specular.hpp"
#include "blocks/benches/figure_bench.hpp"
#include "blocks/figures/ch3/cosn.hpp"

namespace hwsim::schematics {

class CosnBench final : public DeviceBench<CosnBench, figures::Cosn, SpecularBench> {
public:
  static constexpr About about{"cosn", "cos^n",
                               "exact cos^n γ by repeated squaring, one pass a clock per bit of n, microcoded"};
  using DeviceBench::DeviceBench;
  /// The device's configuration from frac_bits, n_bits, guard_bits.
  static figures::Cosn::Config config(ParamReader& r);
  double model(double c, double n) const override { return specular::phong(c, n); }
  microcode::Sequencer* sequencer() override { return &dev.unit.seq; }

private:
  std::string w_meaning() const override { return "W = cos^n γ (COSN.RGP)"; }
};

} // namespace hwsim::schematics
