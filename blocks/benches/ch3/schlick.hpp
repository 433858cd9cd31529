// The bench of Schlick's model W = c/(n − nc + c), with and without the
// Newton step of its reciprocal.
#pragma once

#include "blocks/benches/ch3/specular.hpp"
#include "blocks/benches/figure_bench.hpp"
#include "blocks/figures/ch3/schlick.hpp"

namespace hwsim::schematics {

class SchlickBench final : public DeviceBench<SchlickBench, figures::Schlick, SpecularBench> {
public:
  static constexpr About about{"schlick", "Schlick",
                               "Schlick's specular W = c/(n − nc + c): reciprocal PROM + Newton step"};
  using DeviceBench::DeviceBench;
  /// The device's configuration from frac_bits, n_bits, newton, recip_bits.
  static figures::Schlick::Config config(ParamReader& r);
  /// c / (n − n·c + c) for c > 0, else 0 (the hardware's W saturates at 0).
  double model(double c, double n) const override { return formula(c, n); }
  static double formula(double c, double n) { return c > 0 ? c / (n - n * c + c) : 0.0; }
  /// With and without the Newton step (at the default PROM size of each).
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override { return {"newton", {"1", "0"}}; }

private:
  std::string w_meaning() const override { return "W = cos γ/(n − n cos γ + cos γ) (MUL2: cos γ · r·2^−e)"; }
};

} // namespace hwsim::schematics
