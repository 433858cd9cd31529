// The bench of Figs. 3.6, 3.7 and Lyon's k = 4, 8: one device, four
// catalogue entries by variant, and the two clamps side by side.
#pragma once

#include "blocks/benches/ch3/specular.hpp"
#include "blocks/figures/ch3/fig3_6.hpp"

namespace hwsim::schematics {

class Fig3_6Bench final : public SpecularBench {
public:
  using Variant = figures::Fig3_6::Variant;
  Fig3_6Bench(Simulator& sim, ParamReader r, Variant v);
  static const Info& static_info(Variant v);
  /// The device's configuration from frac_bits, n_bits, clamp (Lyon's models
  /// default to the sign, Figs. 3.6, 3.7 to the figure's PROM).
  static figures::Fig3_6::Config config(ParamReader& r, Variant v);
  const Info& info() const override { return static_info(cfg_.variant); }
  double model(double c, double n) const override;
  /// 1 − 1/a(n): 1 − 2/n (Fig. 3.6), 1 − 16/(7n) (Fig. 3.7), 1 − k/n (Lyon).
  double clamp_cos(double n) const override;
  microcode::Sequencer* sequencer() override { return &dev.seq; }
  /// The two clamps side by side: their rows come out identical.
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override {
    return {"clamp", {"prom", "sign"}};
  }
  const std::string& clamp() const { return clamp_; }
  /// The family's W in double: max(0, 1 − a(n)(1 − c))^k.
  static double model(Variant v, double c, double n);

private:
  std::string w_meaning() const override;
  figures::Fig3_6::Config cfg_;
  std::string clamp_;

public:
  figures::Fig3_6 dev;
};

} // namespace hwsim::schematics
