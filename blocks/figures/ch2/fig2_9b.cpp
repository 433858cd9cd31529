// Fig. 2.9b netlist: TG, and per component Mx1 → ⊗ (one pipeline stage) →
// Sm (+ Mx2: P or Q') → Rg, Rg feeding back into Mx1.
#include "blocks/figures/ch2/fig2_9b.hpp"

namespace hwsim::figures {

TGenerator::TGenerator(Module& parent, std::string name, const Signal& clk, const Signal& dt)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0), zt(*this, "ZT", dt.format(), 0),
      rg(*this, "Rg", dt.format()) {
  // clang-format off
  rg.clk(clk); rg.d(dt); rg.ld(zt.y); rg.load(zero.y);
  // clr, en and sub come from the sequencer (bound by the device).
}

Fig2_9bLane::Fig2_9bLane(Module& parent, std::string name, const Signal& clk, const GpqLane& gpq,
                         const Signal& q_rounded, const Signal& t, Format out)
    : Module(parent, std::move(name)), mx1(*this, "Mx1", gpq.g().format(), 2),
      mul(*this, "MUL", gpq.g().format(), t.format(), gpq.g().format(), Quant::round_half_even, Overflow::saturate,
          1),
      mx2(*this, "Mx2", gpq.g().format(), 2), sm(*this, "Sm", gpq.g().format(), Overflow::saturate),
      rg(*this, "Rg", gpq.g().format()), trn(*this, "TRN", gpq.g().format(), 0, out) {
  mx1.in(0)(gpq.g()); mx1.in(1)(rg.q);
  mul.clk(clk); mul.a(mx1.y); mul.b(t);
  mx2.in(0)(gpq.p()); mx2.in(1)(q_rounded);
  sm.a(mul.p); sm.b(mx2.y);
  rg.clk(clk); rg.d(sm.sum);
  // clang-format on
  trn.x(rg.q);
  // Mx1.sel, Mx2.sel, Rg.en, Rg.clr and Sm's carry/sub are bound by the device.
}

// CT is loaded with ⌊(m − 1)/2⌋: SmM forms m − 1, CTH drops its lowest wire.
Fig2_9b::Fig2_9b(const Placement& at, std::string name, const Config& c)
    : QuadraticSpan(at, std::move(name), c, 1, quad::Formats(c.frac).X),
      cth(*this, "CTH", quad::Formats::m(), -1, quad::Formats::m()),
      m0(*this, "M0", quad::Formats::m(), 0, Format::bit()), tg(*this, "TG", clk, dt.data),
      x(*this, "X", clk, gpq.x, qx.y, tg.t(), formats().unit()),
      y(*this, "Y", clk, gpq.y, qy.y, tg.t(), formats().unit()),
      z(*this, "Z", clk, gpq.z, qz.y, tg.t(), formats().unit()), seq(*this, "SEQ", c.program) {
  cth.x(smm.sum);
  m0.x(m);
  tg.rg.clr(seq.control("TG.Rg.clr"));
  tg.rg.en(seq.control("TG.Rg.en"));
  tg.rg.sub(seq.control("TG.Rg.sub"));
  for (Fig2_9bLane* l : {&x, &y, &z}) {
    l->mx1.sel(seq.control("Mx1.sel"));
    l->mx2.sel(seq.control("Mx2.sel"));
    l->sm.adds(zero.y);
    l->rg.en(seq.control("Rg.en"));
    l->rg.clr(zero.y);
  }
  seq.status("M0")(m0.y);
  wire_common(seq, {&x.trn.y, &y.trn.y, &z.trn.y}, &cth.y);
}

} // namespace hwsim::figures
