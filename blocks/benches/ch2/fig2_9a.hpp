// The bench of Fig. 2.9a: the span normals by direct evaluation of G t² + P t + Q.
#pragma once

#include "blocks/benches/ch2/quad_span.hpp"
#include "blocks/figures/ch2/fig2_9a.hpp"

namespace hwsim::schematics {

inline constexpr About fig2_9a_about{"fig2_9a", "Fig. 2.9a",
                                     "span normals by direct evaluation of G t² + P t + Q, microcoded"};
using Fig2_9aBench = PlainQuadraticBench<figures::Fig2_9a, fig2_9a_about>;

} // namespace hwsim::schematics
