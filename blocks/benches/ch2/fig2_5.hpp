// The bench of Fig. 2.5: z in, y ≈ 1/sqrt(2 + z) against the exact value, the
// coefficient set by name, and the sets' own errors beside the hardware's.
#pragma once

#include "blocks/benches/pin_bench.hpp"
#include "blocks/figures/ch2/fig2_5.hpp"

namespace hwsim::schematics {

/// The 1/sqrt(2 + z) set named by parameter `coeffs` (default "thesis-2",
/// the set the thesis builds Fig. 2.6 with).
const approx::CoeffSet& inv_sqrt_set(ParamReader& r);

/// The configuration of a device on a 1/sqrt(2 + z) polynomial (Figs. 2.5,
/// 2.6) from parameters coeffs, frac_bits and domain and the microprogram
/// `id`, with the coefficient set it was made from.
template <class DeviceConfig> struct InvSqrtConfig : DeviceConfig {
  const approx::CoeffSet* set = nullptr;

  static InvSqrtConfig read(ParamReader& r, const std::string& id) {
    InvSqrtConfig c;
    c.set = &inv_sqrt_set(r);
    c.coeffs = c.set->a;
    c.frac = r.whole("frac_bits", 16, 4, 30);
    c.wide = r.choice("domain", {"thesis", "wide"}) == "wide";
    c.program = r.program(id);
    return c;
  }
};

class Fig2_5Bench final : public DevicePinBench<Fig2_5Bench, figures::Fig2_5, InvSqrtConfig<figures::Fig2_5::Config>> {
public:
  using PinBench::PinBench;
  static constexpr About about{"fig2_5", "Fig. 2.5",
                               "1/sqrt(2+z) by a polynomial in Horner form (Rg1, ⊗1, Sm1, ⊗2, Sm3)"};
  static auto config(ParamReader& r) { return InvSqrtConfig<figures::Fig2_5::Config>::read(r, about.id); }
  std::vector<Pin> pins() const;
  Values reference(const Values& in) const override;
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override;
  std::vector<Table> sweep_analysis(std::size_t samples) override;

  const approx::CoeffSet& set() const { return *cfg_.set; }
};

} // namespace hwsim::schematics
