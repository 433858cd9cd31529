// The bench of Fig. 2.9b: the span normals by Horner's form on one multiplier and one adder a component.
#pragma once

#include "blocks/benches/ch2/quad_span.hpp"
#include "blocks/figures/ch2/fig2_9b.hpp"

namespace hwsim::schematics {

inline constexpr About fig2_9b_about{
    "fig2_9b", "Fig. 2.9b",
    "span normals by Horner (G t + P) t + Q, one MUL and one adder a component, pipelined, microcoded"};
using Fig2_9bBench = PlainQuadraticBench<figures::Fig2_9b, fig2_9b_about>;

} // namespace hwsim::schematics
