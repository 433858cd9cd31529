// The bench of Fig. 2.9a: the span normals by direct evaluation of G t² + P t + Q.
#pragma once

#include "blocks/benches/ch2/quad_span.hpp"
#include "blocks/figures/ch2/fig2_9a.hpp"

namespace hwsim::schematics {

class Fig2_9aBench final : public QuadraticFigureBench<Fig2_9aBench, figures::Fig2_9a> {
public:
  using QuadraticFigureBench::QuadraticFigureBench;
  static constexpr About about{"fig2_9a", "Fig. 2.9a", "span normals by direct evaluation of G t² + P t + Q, microcoded"};
};

} // namespace hwsim::schematics
