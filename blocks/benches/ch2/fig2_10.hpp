// The bench of Fig. 2.10: the span normals by forward differences, and the growth of their rounding.
#pragma once

#include "blocks/benches/ch2/quad_span.hpp"
#include "blocks/figures/ch2/fig2_10.hpp"

namespace hwsim::schematics {

class Fig2_10Bench final : public QuadraticFigureBench<Fig2_10Bench, figures::Fig2_10> {
public:
  using QuadraticFigureBench::QuadraticFigureBench;
  static constexpr About about{
      "fig2_10", "Fig. 2.10", "span normals by forward differences, set-up by Fig. 2.11 (RG, Sm, MUL, BK), microcoded"};
  /// The bound on |Rg2 − (Q' + P·iΔ + G·(iΔ)²)| at pixel i for the Δt word
  /// `dt` (fig2_10.hpp): 2^−(Y+1)(1 + Δt)·i².
  double accumulated_bound(unsigned i, double dt) const;

protected:
  std::vector<Table> scheme_analysis(std::size_t samples) override;
};

} // namespace hwsim::schematics
