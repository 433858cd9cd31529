// The bench of the conventional baseline: a span's end normals and length in,
// the m pixel normals against normalize(N_a + t(N_b − N_a)).
#pragma once

#include "blocks/benches/ch2/span_norm_bench.hpp"
#include "blocks/benches/figure_bench.hpp"
#include "blocks/benches/params.hpp"
#include "blocks/figures/ch2/baseline_norm.hpp"

namespace hwsim::schematics {

class BaselineNormBench final : public DeviceBench<BaselineNormBench, figures::BaselineNorm, SpanNormalsBench> {
public:
  using DeviceBench::DeviceBench;
  static constexpr About about{"baseline_norm", "baseline",
                               "conventional: linear interpolation, then 1/sqrt by PROM seed and Newton–Raphson"};
  /// The device's configuration from parameters frac_bits, seed_bits, nr.
  static figures::BaselineNorm::Config config(ParamReader& r);
  Values reference(const Values& in) const override;
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override { return {"nr", {"1", "2", "3"}}; }
  std::vector<std::string> domain_warnings(const Values& in) const override;
};

} // namespace hwsim::schematics
