// The bench of Fig. 2.6: a pair of unit normals in, their bisector against
// the exact (N_a + N_b)/|N_a + N_b|, and the error by pair angle past the
// polynomial's domain.
#pragma once

#include "blocks/benches/ch2/fig2_5.hpp"
#include "blocks/benches/pin_bench.hpp"
#include "blocks/figures/ch2/fig2_6.hpp"

namespace hwsim::schematics {

class Fig2_6Bench final : public DevicePinBench<Fig2_6Bench, figures::Fig2_6, InvSqrtConfig<figures::Fig2_6::Config>> {
public:
  using PinBench::PinBench;
  static constexpr About about{"fig2_6", "Fig. 2.6", "bisection step N = (N_a + N_b)/sqrt(2+z), z = 2 N_a·N_b"};
  static auto config(ParamReader& r) { return InvSqrtConfig<figures::Fig2_6::Config>::read(r, about.id); }
  std::vector<Pin> pins() const;
  Values reference(const Values& in) const override;
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override;
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override;
  std::vector<SweepDimension> sweep_dimensions() const override { return {}; } // random pairs of unit normals
  std::vector<Table> sweep_analysis(std::size_t samples) override;
  std::vector<std::string> domain_warnings(const Values& in) const override;

  const approx::CoeffSet& set() const { return *cfg_.set; }
  double max_angle() const { return cfg_.wide ? 90.0 : 45.0; }
};

} // namespace hwsim::schematics
