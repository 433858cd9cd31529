// The bench of `cosn`: exact cos^n γ by repeated squaring, the baseline the
// reduced-degree models are measured against.
#pragma once

#include "blocks/benches/figure_bench.hpp"
#include "blocks/benches/ch3/specular.hpp"
#include "blocks/figures/ch3/cosn.hpp"

namespace hwsim::schematics {

class CosnBench final : public FigureBench<CosnBench, SpecularBench> {
public:
  CosnBench(Simulator& sim, const Params& p);
  static const Info& static_info();
  /// The device's configuration from frac_bits, n_bits, guard_bits.
  static figures::Cosn::Config config(ParamReader& r);
  double model(double c, double n) const override { return specular::phong(c, n); }
  microcode::Sequencer* sequencer() override { return &dev.unit.seq; }

private:
  CosnBench(Simulator& sim, ParamReader r, const Params& p);
  std::string w_meaning() const override { return "W = cos^n γ (COSN.RGP)"; }
  figures::Cosn::Config cfg_;

public:
  figures::Cosn dev;
};

} // namespace hwsim::schematics
