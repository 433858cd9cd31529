// Fig. 2.9a netlist. Rounding: t² and both products round half-even to X =
// F + 6 fraction bits; the sums are exact; the output drops the guard bits
// with Q' carrying the half LSB, so it rounds to nearest. Per component and
// pixel, against the same quadratic at the same t:
//   |error before the output rounding| ≤ (½ + ½ + ½|G|)·2^−X ≤ 2·2^−X
//   (P·t; G·t²; t²'s rounding through |G| ≤ 2), i.e. ≤ 0.03 LSB of F.
#include "blocks/figures/ch2/fig2_9a.hpp"

namespace hwsim::figures {

Fig2_9aLane::Fig2_9aLane(Module& parent, std::string name, const Signal& clk, const GpqLane& gpq,
                         const Signal& q_rounded, const Signal& t, const Signal& t2, Format out)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0),
      mul1(*this, "MUL1", gpq.p().format(), t.format(), gpq.p().format(), Quant::round_half_even, Overflow::saturate),
      mul2(*this, "MUL2", gpq.g().format(), t2.format(), gpq.g().format(), Quant::round_half_even, Overflow::saturate),
      sm2(*this, "Sm2", gpq.g().format(), Overflow::saturate), sm3(*this, "Sm3", gpq.g().format(), Overflow::saturate),
      trn(*this, "TRN", gpq.g().format(), 0, out) {
  // clang-format off
  mul1.clk(clk); mul1.a(gpq.p()); mul1.b(t);
  mul2.clk(clk); mul2.a(gpq.g()); mul2.b(t2);
  sm2.a(mul1.p); sm2.b(mul2.p); sm2.adds(zero.y);
  sm3.a(sm2.sum); sm3.b(q_rounded); sm3.adds(zero.y);
  trn.x(sm3.sum);
}

// CT is loaded with m − 2 (the thesis's CT ← m − 2): the loop emits m − 1
// pixels, the last instruction the m-th.
Fig2_9a::Fig2_9a(const Placement& at, std::string name, const Config& c)
    : QuadraticSpan(at, std::move(name), c, 2, quad::Formats(c.frac).X),
      zt(*this, "ZT", formats().t(), 0), rg(*this, "Rg", formats().t()),
      mul(*this, "MUL", formats().t(), formats().t(), Format::u(1 + formats().X, formats().X), Quant::round_half_even,
          Overflow::saturate),
      x(*this, "X", clk, gpq.x, qx.y, rg.q, mul.p, formats().unit()),
      y(*this, "Y", clk, gpq.y, qy.y, rg.q, mul.p, formats().unit()),
      z(*this, "Z", clk, gpq.z, qz.y, rg.q, mul.p, formats().unit()),
      seq(*this, "SEQ", c.program) {
  rg.clk(clk); rg.d(dt.data); rg.ld(zt.y); rg.load(zero.y); rg.sub(zero.y);
  rg.clr(seq.control("Rg.clr")); rg.en(seq.control("Rg.en"));
  mul.clk(clk); mul.a(rg.q); mul.b(rg.q);
  // clang-format on
  wire_common(seq, {&x.trn.y, &y.trn.y, &z.trn.y});
}

} // namespace hwsim::figures
