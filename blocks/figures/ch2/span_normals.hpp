// What every normal generator of chapter 2 is to Fig. 4.10's BVNT: a span's
// end normals N_a, N_b and its length m in input registers (pins the host
// loads), and one pixel normal a clock out with its strobe — the baseline's
// normaliser, Fig. 2.7's linear interpolators, the quadratic schemes' output
// words. Its done is its sequencer's; its pixel normals and their strobe
// are what its sinks store and on what.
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

  /// The pixel normal of this clock, component i (s2.F): sink i's word.
  const Signal& n(std::size_t i) const { return sinks_[i]->d.signal(); }
  /// High in a clock that streams a pixel: the sinks' strobe.
  const Signal& valid() const { return sinks_[0]->valid.signal(); }
  /// The span has finished (the sequencer's done).
  const Signal& done() const { return *done_; }
  /// The sinks that store the stream (x, y, z), which whoever loads a span clears.
  std::array<blocks::Sink*, 3> sinks() const { return sinks_; }

  /// The end normals' and the pixels' word, s2.F.
  static Format unit(int frac) { return Format::s(frac + 2, frac); }
  /// m: 2–256 in the domain, 257–511 run with a warning.
  static Format m_format() { return Format::u(9, 0); }

protected:
  /// At the top of a simulator, on pins of its own, or inside a parent
  /// module on its clock and start, keeping its pins (Placement).
  SpanNormals(const Placement& at, std::string name, int frac)
      : Device(at, std::move(name)), nax(*this, "nax", unit(frac)), nay(*this, "nay", unit(frac)),
        naz(*this, "naz", unit(frac)), nbx(*this, "nbx", unit(frac)), nby(*this, "nby", unit(frac)),
        nbz(*this, "nbz", unit(frac)), m(*this, "m", m_format()) {
    for (Signal* s : {&nax, &nay, &naz, &nbx, &nby, &nbz, &m}) s->set_external();
  }
  /// Names the sinks the device streams into (x, y, z, their d and valid
  /// wired) and its sequencer's done: what n(), valid(), sinks() and done()
  /// return. Once, in the device's constructor.
  void streams_into(std::array<blocks::Sink*, 3> sinks, const Signal& done) {
    sinks_ = sinks;
    done_ = &done;
  }

private:
  std::array<blocks::Sink*, 3> sinks_{};
  const Signal* done_ = nullptr;
};

/// Contents of the Δt PROM addressed by m − 1 (0…255): word k = 1/k rounded
/// to nearest in `f` (u1.T); word 0 (m = 1, outside the domain) holds 1 so
/// the hardware still ends.
std::vector<std::uint64_t> reciprocal_words(Format f);

/// Δt = 1/(m − 1) and the pixel count of a device that steps t by Δt a
/// pixel (BaselineNorm, Fig2_7, BaselineSpecular), in its members of the
/// names below: DECM = m − 1 addresses the Δt PROM (reciprocal_words) and
/// is CT's load value; CT loads on SEQ's CT.load and counts down on `en`.
template <class D> void wire_delta_t_and_count(D& d, const Signal& en) {
  // clang-format off
  d.decm.a(d.m); d.decm.b(d.one9.y); d.decm.subtracts(d.one.y);
  d.prom.addr(d.decm.sum);
  d.ct.clk(d.clk); d.ct.ld(d.decm.sum); d.ct.load(d.seq.control("CT.load")); d.ct.en(en);
  d.ct.up(d.zero.y); d.ct.clr(d.zero.y);
  // clang-format on
}

} // namespace hwsim::figures
