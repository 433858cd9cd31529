// The host's side of a normal generator's pins and sinks, which the span
// benches (baseline, Figs. 2.7, 2.9a, 2.9b, 2.10) share.
#pragma once

#include "blocks/benches/bench.hpp"
#include "blocks/figures/ch2/span_normals.hpp"
#include "blocks/figures/trio.hpp"
#include "blocks/primitives/sink.hpp"

#include <span>
#include <string>

namespace hwsim::schematics {

/// Writes na, nb (three components each) and the span length `m` into the
/// generator's pins, in that order (InputError naming the port if a value does not fit).
void load_ends(figures::SpanNormals& dev, std::span<const double> na, std::span<const double> nb, double m);

/// Empty while no sink holds more than `m` words, else what does ("OUT
/// holds 17 normals for a span of 16 pixels").
std::string span_overrun(const std::string& label, const blocks::Sink& x, const blocks::Sink& y, const blocks::Sink& z,
                         std::size_t m, const char* what = "normals");

} // namespace hwsim::schematics
