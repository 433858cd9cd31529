// The bench of Fig. 2.7: a span's end normals and length in, the m pixel
// normals against the slerp normal, and depth, clocks and error by span angle
// and length.
#pragma once

#include "blocks/benches/ch2/span_norm_bench.hpp"
#include "blocks/benches/figure_bench.hpp"
#include "blocks/benches/params.hpp"
#include "blocks/figures/ch2/fig2_7.hpp"

namespace hwsim::schematics {

class Fig2_7Bench final : public FigureBench<Fig2_7Bench, SpanNormalsBench> {
public:
  Fig2_7Bench(Simulator& sim, ParamReader r);
  static constexpr About about{"fig2_7", "Fig. 2.7",
                               "adaptive normalisation of a span: bisection to error d, then linear interpolation"};
  /// The device's configuration from parameters coeffs, frac_bits, d, domain.
  static figures::Fig2_7::Config config(ParamReader& r);
  Values reference(const Values& in) const override;
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override {
    return {"d", {"0.02", "0.005", "0.001"}};
  }
  std::vector<Table> sweep_analysis(std::size_t samples) override;
  std::vector<std::string> domain_warnings(const Values& in) const override;

  const approx::CoeffSet& set() const { return *set_; }
  double threshold() const { return cfg_.d; }
  bool wide() const { return cfg_.wide; }
  int frac() const { return cfg_.frac; }

protected:
  std::string ends_domain() const override;

private:
  const approx::CoeffSet* set_ = nullptr;
  figures::Fig2_7::Config cfg_;

public:
  figures::Fig2_7 dev;
};

} // namespace hwsim::schematics
