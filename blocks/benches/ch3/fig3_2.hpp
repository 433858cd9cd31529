// The bench of Fig. 3.2: a span's Δφ, cos β, ψ, φ and m in (the angular
// set-up's words), cos γ per pixel against cos β·cos(ψ − iΔφ), and the error
// against the PROM's size.
#pragma once

#include "blocks/benches/ch3/angular_setup.hpp"
#include "blocks/benches/figure_bench.hpp"
#include "blocks/benches/params.hpp"
#include "blocks/figures/ch3/fig3_2.hpp"

namespace hwsim::schematics {

class Fig3_2Bench final : public DeviceBench<Fig3_2Bench, figures::Fig3_2> {
public:
  using DeviceBench::DeviceBench;
  static constexpr About about{"fig3_2", "Fig. 3.2",
                               "cos γ = cos β·cos(ψ − tΔφ) along a span (PSm, PROM of cosines), microcoded"};
  /// The device's configuration from frac_bits, prom_addr_bits, prom_data_bits.
  static figures::Fig3_2::Config config(ParamReader& r);
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  std::map<std::string, std::string> parameters() const override;
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override;
  std::vector<SweepDimension> sweep_dimensions() const override {
    return scalar_dimensions({"phi", "m"});
  } // dphi, cos_beta, psi set up from the span
  std::vector<Table> sweep_analysis(std::size_t samples) override;

  /// Writes one span's words into `dev`'s pins (φ's word is (m − 1)·Δφ's,
  /// exactly) and clears its frame-buffer port; InputError for a span the
  /// device cannot take.
  static void load_span(figures::Fig3_2& dev, double dphi, double cos_beta, double psi, double phi, int m);
  /// Inputs for a span from end normals and H, through angular::span_setup.
  static Values inputs_for(const angular::Vec3& na, const angular::Vec3& nb, const angular::Vec3& h, int m);

protected:
  std::string overrun() const override;

private:
  int m_ = 0; // span length of the last load
};

} // namespace hwsim::schematics
