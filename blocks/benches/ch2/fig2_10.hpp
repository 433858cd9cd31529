// The bench of Fig. 2.10: the span normals by forward differences, and the growth of their rounding.
#pragma once

#include "blocks/benches/figure_bench.hpp"
#include "blocks/benches/ch2/quad_span.hpp"
#include "blocks/figures/ch2/fig2_10.hpp"

namespace hwsim::schematics {

class Fig2_10Bench final : public FigureBench<Fig2_10Bench, QuadraticSpanBench> {
public:
  Fig2_10Bench(Simulator& sim, ParamReader r);
  static const Info& static_info();
  static figures::QuadraticSpan::Config config(ParamReader& r) {
    return QuadraticSpanBench::config(r, "fig2_10", figures::Fig2_10::control_fields(), figures::Fig2_10::status_inputs());
  }
  /// The bound on |Rg2 − (Q' + P·iΔ + G·(iΔ)²)| at pixel i for the Δt word
  /// `dt` (fig2_10.hpp): 2^−(Y+1)(1 + Δt)·i².
  double accumulated_bound(unsigned i, double dt) const;

protected:
  std::vector<Table> scheme_analysis(std::size_t samples) override;

public:
  figures::Fig2_10 dev;
};

} // namespace hwsim::schematics
