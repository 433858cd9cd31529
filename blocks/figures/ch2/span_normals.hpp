// What every normal generator of chapter 2 is to Fig. 4.10's BVNT: a span's
// end normals N_a, N_b and its length m in input registers (pins the host
// loads), and one pixel normal a clock out with its strobe — the baseline's
// normaliser, Fig. 2.7's linear interpolators, the quadratic schemes' output
// words. Its done is its sequencer's.
#pragma once

#include "blocks/figures/device.hpp"
#include "blocks/primitives/sink.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hwsim::figures {

class SpanNormals : public Device {
public:
  Signal nax, nay, naz; // N_a (an input register the host loads)
  Signal nbx, nby, nbz; // N_b
  Signal m;             // span length, both ends included

  /// The pixel normal of this clock, component i (s2.F).
  virtual const Signal& n(std::size_t i) const = 0;
  /// High in a clock that streams a pixel.
  virtual const Signal& valid() = 0;
  /// The span has finished (the sequencer's done).
  virtual const Signal& done() = 0;
  /// The sinks that store the stream (x, y, z), which whoever loads a span clears.
  virtual std::array<blocks::Sink*, 3> sinks() = 0;

  /// The end normals' and the pixels' word, s2.F.
  static Format unit(int frac) { return Format::s(frac + 2, frac); }
  /// m: 2–256 in the domain, 257–511 run with a warning.
  static Format m_format() { return Format::u(9, 0); }

protected:
  /// At the top of a simulator (`clk`, `start` unused: its own pins), or
  /// inside a parent module on its `clk` and `start`, keeping its pins.
  template <class Place>
  SpanNormals(Place& place, std::string name, const Signal* clk, const Signal* start, int frac)
      : Device(place, std::move(name), clk, start, Pins::keep), nax(*this, "nax", unit(frac)),
        nay(*this, "nay", unit(frac)), naz(*this, "naz", unit(frac)), nbx(*this, "nbx", unit(frac)),
        nby(*this, "nby", unit(frac)), nbz(*this, "nbz", unit(frac)), m(*this, "m", m_format()) {
    for (Signal* s : {&nax, &nay, &naz, &nbx, &nby, &nbz, &m}) s->set_external();
  }
};

/// Contents of the Δt PROM addressed by m − 1 (0…255): word k = 1/k rounded
/// to nearest in `f` (u1.T); word 0 (m = 1, outside the domain) holds 1 so
/// the hardware still ends.
std::vector<std::uint64_t> reciprocal_words(Format f);

} // namespace hwsim::figures
