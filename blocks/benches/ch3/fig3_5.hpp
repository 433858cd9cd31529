// The bench of Fig. 3.5: a span's I(0), I(1), the step's cosine and m in,
// I per pixel against the recurrence's closed form, and the thesis's
// step-cosine approximation against the exact one.
#pragma once

#include "blocks/benches/ch3/angular_setup.hpp"
#include "blocks/benches/figure_bench.hpp"
#include "blocks/benches/params.hpp"
#include "blocks/figures/ch3/fig3_5.hpp"

#include <array>

namespace hwsim::schematics {

class Fig3_5Bench final : public FigureBench<Fig3_5Bench> {
public:
  Fig3_5Bench(Simulator& sim, ParamReader r);
  static constexpr About about{
      "fig3_5", "Fig. 3.5",
      "diffuse N·L by the spherical-angular recurrence (serves N·H too: it is linear), microcoded"};
  /// The device's configuration from frac_bits.
  static figures::Fig3_5::Config config(ParamReader& r);
  std::vector<PortSpec> ports() const override;
  void load(const Values& in) override;
  Values outputs() const override;
  Values reference(const Values& in) const override;
  std::pair<std::string, std::vector<std::string>> sweep_variants() const override {
    return {"cos", {"exact", "thesis"}};
  }
  std::vector<Values> sweep_inputs(std::size_t samples, std::uint64_t seed,
                                   const std::map<std::string, Range>& ranges) const override;
  std::vector<SweepDimension> sweep_dimensions() const override;
  std::vector<Table> sweep_analysis(std::size_t samples) override;

  /// The thesis's cos(φ/m) ≈ (cos φ − 1)/m² + 1, with m − 1 for m (a span
  /// with both ends has m − 1 steps): the host's set-up for cos=thesis.
  static double thesis_cos(double phi, int m);
  /// The exact solution of x(t+1) = 2c·x(t) − x(t−1) through x(0) = i0,
  /// x(1) = i1 (|c| ≤ 1): i0·cos(tθ) + (i1 − c·i0)·sin(tθ)/sin θ, θ = acos c.
  static double closed_form(double i0, double i1, double c, int t);
  /// Inputs for a span of N·V, V a constant unit vector (L or H), from its end
  /// normals: i0 = N_a·V, i1 = N(1/(m−1))·V on the slerp, and the step's
  /// cosine (cos=exact) or φ (cos=thesis).
  static Values inputs_for(const std::array<double, 3>& na, const std::array<double, 3>& nb,
                           const std::array<double, 3>& v, int m, bool thesis);
  /// Writes one span into `dev`'s pins (I(0), I(1), the step's cosine `c`,
  /// m − 2) and clears its frame-buffer port; InputError, naming `cos_port`
  /// for c, if a word does not fit or the recurrence would leave ±2.
  static void load_span(figures::Fig3_5& dev, double i0, double i1, double c, int m, const char* cos_port);
  bool thesis() const { return thesis_; }

protected:
  std::string overrun() const override;

private:
  figures::Fig3_5::Config cfg_;
  bool thesis_;
  int m_ = 0;

public:
  figures::Fig3_5 dev;
};

} // namespace hwsim::schematics
