// The bench of Fig. 2.9b: the span normals by Horner's form on one multiplier and one adder a component.
#pragma once

#include "blocks/benches/figure_bench.hpp"
#include "blocks/benches/ch2/quad_span.hpp"
#include "blocks/figures/ch2/fig2_9b.hpp"

namespace hwsim::schematics {

class Fig2_9bBench final : public FigureBench<Fig2_9bBench, QuadraticSpanBench> {
public:
  Fig2_9bBench(Simulator& sim, ParamReader r);
  static const Info& static_info();
  static figures::QuadraticSpan::Config config(ParamReader& r) {
    return QuadraticSpanBench::config(r, "fig2_9b", figures::Fig2_9b::control_fields(), figures::Fig2_9b::status_inputs());
  }

public:
  figures::Fig2_9b dev;
};

} // namespace hwsim::schematics
