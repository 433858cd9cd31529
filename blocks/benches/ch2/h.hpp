// The bench of h: r in, h(r) ≈ 1/sqrt(2(1 + r)) against the exact value, the
// coefficient set by name, and the sets' own errors beside the thesis's claims.
#pragma once

#include "blocks/benches/pin_bench.hpp"
#include "blocks/figures/ch2/h_block.hpp"

namespace hwsim::schematics {

/// The h coefficient sets (approx::h_sets(), fitted once per process).
const std::vector<approx::CoeffSet>& h_coefficient_sets();
/// The set named `name` ("thesis-3", "minimax-abs-2", …); InputError naming
/// the valid ones if there is none.
const approx::CoeffSet& h_coefficient_set(const std::string& name);
/// The sets a sweep compares side by side: the thesis's third-order one and
/// the fitted second- and third-order minimax ones.
std::vector<std::string> h_sweep_sets();

/// The h coefficient set named by parameter `coeffs` (default "thesis-3").
const approx::CoeffSet& h_set(ParamReader& r);

class HBench final : public PinBench<HBench> {
public:
  HBench(Simulator& sim, ParamReader r);
  static constexpr About about{"h", "§2.2 (no figure)",
                               "h(r) = 1/sqrt(2(1 + r)), the centre-normal scale, by a Horner chain"};
  std::vector<Pin> pins() const;
  Values reference(const Values& in) const override;
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override;
  std::vector<Table> sweep_analysis(std::size_t samples) override;

  const approx::CoeffSet& set() const { return set_; }

private:
  const approx::CoeffSet& set_;
  int frac_;

public:
  figures::HBlock dev;
};

} // namespace hwsim::schematics
