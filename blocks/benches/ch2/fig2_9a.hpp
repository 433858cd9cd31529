// The bench of Fig. 2.9a: the span normals by direct evaluation of G t² + P t + Q.
#pragma once

#include "blocks/benches/figure_bench.hpp"
#include "blocks/benches/ch2/quad_span.hpp"
#include "blocks/figures/ch2/fig2_9a.hpp"

namespace hwsim::schematics {

class Fig2_9aBench final : public FigureBench<Fig2_9aBench, QuadraticSpanBench> {
public:
  Fig2_9aBench(Simulator& sim, ParamReader r);
  static const Info& static_info();
  static figures::QuadraticSpan::Config config(ParamReader& r) {
    return QuadraticSpanBench::config(r, "fig2_9a", figures::Fig2_9a::control_fields(), figures::Fig2_9a::status_inputs());
  }

public:
  figures::Fig2_9a dev;
};

} // namespace hwsim::schematics
