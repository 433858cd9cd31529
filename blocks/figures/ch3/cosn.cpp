// The cos^n powering unit and the `cosn` device. Formats: X and P in
// cos γ's format (s2.F: |X|, |P| ≤ 1, the 1 exact) — with guard_bits = g,
// s2.(F+g) — every product rounded to nearest even and saturated; n unsigned
// (u8.0 by default). Two multipliers
// work in the same clock (MUL1 squares X while MUL2 multiplies P by the old X
// or by 1), so a pass is one clock; one multiplier would take two. The
// rounding error: each product adds ≤ ½ LSB, and an error in X^(2^i) reaches
// the result scaled by at most n/2^i (d(x^m)/dx ≤ m for |x| ≤ 1), so
// |W − c^n| ≤ ½(n + passes) LSB — the derivation tests/blocks/ch3_specular_test.cpp
// uses. That is up to ~log2(n) bits lost at F bits (measured: 41 LSB at
// n = 200, F = 16); guard_bits = 8 (26-bit multipliers) buys them back.
#include "blocks/figures/ch3/cosn.hpp"

#include "blocks/figures/formats.hpp"

#include <bit>

namespace hwsim::figures {

CosnUnit::CosnUnit(Module& parent, std::string name, Format fc, Format fx, Format fn, microcode::Program prog)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0),
      k1(*this, "K1", fx, blocks::Constant::bits_for(fx, 1.0)), k3(*this, "K3", fn, 3),
      mul1(*this, "MUL1", fx, fx, fx, Quant::round_half_even, Overflow::saturate),
      mul2(*this, "MUL2", fx, fx, fx, Quant::round_half_even, Overflow::saturate), cw(*this, "CW", fc, 0, fx),
      shn(*this, "SHN", fn, -1, fn), n0(*this, "N0", fn, 0, Format::bit()), msx(*this, "MSX", fx, 2),
      msn(*this, "MSN", fn, 2), msp(*this, "MSP", fx, 2), msb(*this, "MSB", fx, 2), rgx(*this, "RGX", fx),
      rgn(*this, "RGN", fn), rgp(*this, "RGP", fx), cmpn(*this, "CMPN", fn), seq(*this, "SEQ", std::move(prog)) {
  if (fx.frac < fc.frac || fx.int_bits() < fc.int_bits() || !fx.is_signed)
    throw std::invalid_argument("CosnUnit: the working format must hold every cos γ word exactly");
  const Signal& ld = seq.control("LD");
  // clang-format off
  msx.in(0)(mul1.p); msx.in(1)(cw.y); msx.sel(ld);
  msn.in(0)(shn.y); msn.sel(ld);
  msp.in(0)(mul2.p); msp.in(1)(k1.y); msp.sel(ld);
  rgx.d(msx.y); rgx.en(seq.control("RGX.en")); rgx.clr(zero.y);
  rgn.d(msn.y); rgn.en(seq.control("RGN.en")); rgn.clr(zero.y);
  rgp.d(msp.y); rgp.en(seq.control("RGP.en")); rgp.clr(zero.y);
  shn.x(rgn.q);
  n0.x(rgn.q);
  msb.in(0)(k1.y); msb.in(1)(rgx.q); msb.sel(n0.y);
  mul1.a(rgx.q); mul1.b(rgx.q);
  mul2.a(rgp.q); mul2.b(msb.y);
  cmpn.a(rgn.q); cmpn.b(k3.y);
  // clang-format on
  seq.status("N_gt3")(cmpn.gt);
}

void CosnUnit::connect(const Signal& clk, const Signal& start, const Signal& c, const Signal& nn) {
  cw.x(c);
  msn.in(1)(nn);
  for (blocks::Register* r : {&rgx, &rgn, &rgp}) r->clk(clk);
  mul1.clk(clk);
  mul2.clk(clk);
  seq.clk(clk);
  seq.start(start);
}

unsigned CosnUnit::clocks(unsigned n) { return 1 + std::max(2u, static_cast<unsigned>(std::bit_width(n))); }

template <class Place> Cosn::Cosn(Place& place, std::string name, const Signal* clk_in, const Config& c)
    : SpecularModel(place, std::move(name), clk_in, c.frac, c.n_bits, formats::unit(c.frac + c.guard_bits)),
      unit(*this, "COSN", cos_gamma.format(), formats::unit(c.frac + c.guard_bits), n.format(), c.program) {
  if (!parent()) unit.connect(clk, start(), cos_gamma, n); // alone; inside a parent, cos_stream()
  // RG3–RG5 load with the powering unit's operands (LD, the first clock).
  colour_stage(unit.result(), unit.seq.control("LD"));
}

template Cosn::Cosn(Simulator&, std::string, const Signal*, const Config&);
template Cosn::Cosn(Module&, std::string, const Signal*, const Config&);

} // namespace hwsim::figures
