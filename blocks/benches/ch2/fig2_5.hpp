// The bench of Fig. 2.5: z in, y ≈ 1/sqrt(2 + z) against the exact value, the
// coefficient set by name, and the sets' own errors beside the hardware's.
#pragma once

#include "blocks/benches/pin_bench.hpp"
#include "blocks/figures/ch2/fig2_5.hpp"

namespace hwsim::schematics {

/// The 1/sqrt(2 + z) set named by parameter `coeffs` (default "thesis-2",
/// the set the thesis builds Fig. 2.6 with).
const approx::CoeffSet& inv_sqrt_set(ParamReader& r);

class Fig2_5Bench final : public PinBench<Fig2_5Bench> {
public:
  Fig2_5Bench(Simulator& sim, ParamReader r);
  static constexpr About about{"fig2_5", "Fig. 2.5", "1/sqrt(2+z) by a polynomial in Horner form (Rg1, ⊗1, Sm1, ⊗2, Sm3)"};
  std::vector<Pin> pins() const;
  Values reference(const Values& in) const override;
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override;
  std::vector<Table> sweep_analysis(std::size_t samples) override;

  const approx::CoeffSet& set() const { return set_; }

private:
  const approx::CoeffSet& set_;
  int frac_;
  bool wide_;

public:
  figures::Fig2_5 dev;
};

} // namespace hwsim::schematics
