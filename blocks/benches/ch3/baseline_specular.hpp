// The bench of the conventional specular path: a span's end normals, H, n
// and ks in (or one cos γ, as a flat two-pixel span), W and ks·W per pixel
// against the method in double.
#pragma once

#include "blocks/benches/figure_bench.hpp"
#include "blocks/benches/params.hpp"
#include "blocks/figures/ch3/baseline_specular.hpp"

namespace hwsim::schematics {

class BaselineSpecularBench final : public DeviceBench<BaselineSpecularBench, figures::BaselineSpecular> {
public:
  using DeviceBench::DeviceBench;
  static constexpr About about{
      "baseline_specular", "baseline",
      "conventional specular: interpolated normal normalised per pixel, N·H, exact cos^n, microcoded"};
  /// The device's configuration from frac_bits, seed_bits, nr, guard_bits.
  static figures::BaselineSpecular::Config config(ParamReader& r);
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override {
    return {"guard_bits", {"0", "8"}};
  }
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override;
  std::vector<SweepDimension> sweep_dimensions() const override {
    return scalar_dimensions({"m"});
  } // normals, H, n from a ladder, ks: drawn
  std::vector<Table> sweep_analysis(std::size_t samples) override;
  std::vector<std::string> domain_warnings(const Values& in) const override;

  int frac_bits() const { return cfg_.frac; }
  int guard_bits() const { return cfg_.guard_bits; }

protected:
  std::string overrun() const override;

private:
  std::size_t m_ = 2;
};

} // namespace hwsim::schematics
