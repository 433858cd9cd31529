// Fig. 2.7 netlist, the segment stack and the linear interpolators.
//
// Formats (F = frac_bits, default 16; T = F + 10):
//   N_a, N_b, L, R, STK, n   s2.F      unit components
//   NORM                     see Bisector (fig2_6.hpp)
//   z₀, 2 − z₀               s3/s4.(F+3) NORM's z before Rg1
//   E                        s2.(F+8)  (2 − z₀)/8 and /32 are exact by wiring; 8
//                                      levels of ÷4 by truncation cost < 8 LSB
//                                      of 2^−(F+8) — far below the margin of
//                                      5/32 over the bound (0.6 % of E at 90°)
//   Δt                       u1.T      ≤ 1
//   Du = Δt·2^k              u8.T      K ≤ 7 and Δt ≤ 1/2 once K > 0 (m = 2 stops at
//                                      K = 0): Du < 2^7
//   s, s + Du                u9.T      s < 1 + Du
//   m, m − 1, CT             u9        m in 2–256 (257–511 run, warned)
//   CTL, CTS, lvl            u4        K ≤ 8
// Why T = F + 10: pixel i's position is i·Du, so Δt's rounding (½·2^−T)
// grows to (m − 1)·½·2^−T ≤ 255·2^−(F+11) = 0.12 LSB of t at the last
// pixel, moving N by ≤ |dN/dt|·that ≤ (π/2)·0.12 = 0.2 LSB.
//
// LI rounds the product s·(R − L) half-even to F bits and adds L exactly, so
// a pixel's N is the rounded linear interpolation of the rounded segment
// ends: ±½ LSB per component on top of the ends' own error.
#include "blocks/figures/ch2/fig2_7.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hwsim::figures {

// ---- SegmentStack ----

SegmentStack::Entry::Entry(Module& parent, std::string name, Format fv, Format fl)
    : Module(parent, std::move(name)), x(*this, "x", fv), y(*this, "y", fv), z(*this, "z", fv), lvl(*this, "lvl", fl),
      mx(*this, "Mx", fv, 2), my(*this, "My", fv, 2), mz(*this, "Mz", fv, 2), ml(*this, "Ml", fl, 2) {
  x.d(mx.y);
  y.d(my.y);
  z.d(mz.y);
  lvl.d(ml.y);
}

SegmentStack::SegmentStack(Module& parent, std::string name, int depth, const Signal& clk, Signals3 push_v,
                           const Signal& push_lvl, const Signal& en, const Signal& pop)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0), zv(*this, "ZV", push_v[0]->format(), 0),
      zl(*this, "ZL", push_lvl.format(), 0) {
  const Format fv = push_v[0]->format(), fl = push_lvl.format();
  for (int i = 0; i < depth; ++i) e.push_back(std::make_unique<Entry>(*this, fmt::format("E{}", i), fv, fl));
  for (std::size_t i = 0; i < e.size(); ++i) {
    Entry& en_i = *e[i];
    blocks::Register* regs[] = {&en_i.x, &en_i.y, &en_i.z, &en_i.lvl};
    blocks::Multiplexer* mux[] = {&en_i.mx, &en_i.my, &en_i.mz, &en_i.ml};
    for (int k = 0; k < 4; ++k) {
      regs[k]->clk(clk);
      regs[k]->en(en);
      regs[k]->clr(zero.y);
      mux[k]->sel(pop);
    }
    // From above on a push: the entry before, or the pushed word at the top.
    if (i == 0) {
      en_i.mx.in(0)(*push_v[0]);
      en_i.my.in(0)(*push_v[1]);
      en_i.mz.in(0)(*push_v[2]);
      en_i.ml.in(0)(push_lvl);
    } else {
      en_i.mx.in(0)(e[i - 1]->x.q);
      en_i.my.in(0)(e[i - 1]->y.q);
      en_i.mz.in(0)(e[i - 1]->z.q);
      en_i.ml.in(0)(e[i - 1]->lvl.q);
    }
    // From below on a pop: the entry after, or zeros at the bottom.
    if (i + 1 < e.size()) {
      en_i.mx.in(1)(e[i + 1]->x.q);
      en_i.my.in(1)(e[i + 1]->y.q);
      en_i.mz.in(1)(e[i + 1]->z.q);
      en_i.ml.in(1)(e[i + 1]->lvl.q);
    } else {
      en_i.mx.in(1)(zv.y);
      en_i.my.in(1)(zv.y);
      en_i.mz.in(1)(zv.y);
      en_i.ml.in(1)(zl.y);
    }
  }
}

const Signal& SegmentStack::top(std::size_t i) const {
  const Entry& t = *e.front();
  return i == 0 ? t.x.q : i == 1 ? t.y.q : t.z.q;
}

// ---- LinearInterpolator ----

LinearInterpolator::LinearInterpolator(Module& parent, std::string name, const Signal& clk, Signals3 l, Signals3 r,
                                       const Signal& s, int frac)
    : Module(parent, std::move(name)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      sn(*this, "SN", s.format(), 0, Format::u(frac + 5, frac + 4)),
      smd(*this, "SmD", Fig2_7::unit(frac), Fig2_7::unit(frac), Format::s(frac + 3, frac)),
      mul(*this, "MUL", Format::s(frac + 3, frac), sn.y.format(), Fig2_7::unit(frac), Quant::round_half_even,
          Overflow::saturate),
      sm(*this, "Sm", Fig2_7::unit(frac), Overflow::saturate) {
  sn.x(s);
  for (std::size_t i = 0; i < 3; ++i) {
    smd[i].a(*r[i]);
    smd[i].b(*l[i]);
    smd[i].subtracts(one.y);
    mul[i].clk(clk);
    mul[i].a(smd[i].sum);
    mul[i].b(sn.y);
    sm[i].a(*l[i]);
    sm[i].b(mul[i].p);
    sm[i].adds(zero.y);
  }
}

// ---- the device ----

Fig2_7::Fig2_7(const Placement& at, std::string name, const Config& c)
    : SpanNormals(at, std::move(name), c.frac), frac_(c.frac), zero(*this, "ZERO", Format::bit(), 0),
      one(*this, "ONE", Format::bit(), 1), seq(*this, "SEQ", c.program), one9(*this, "ONE9", Format::u(9, 0), 1),
      decm(*this, "DECM", Format::u(9, 0)), prom(*this, "PROM", Format::u(9, 0), t_format(frac_),
                                                 reciprocal_words(t_format(frac_)), blocks::PastEnd::last_word),
      ct(*this, "CT", 9), mxa(*this, "MxA", unit(frac_), 3u), mxb(*this, "MxB", unit(frac_), 3u),
      norm(*this, "NORM", clk, seq.control("NORM.en"), {&mxa.x.y, &mxa.y.y, &mxa.z.y}, {&mxb.x.y, &mxb.y.y, &mxb.z.y},
           c.coeffs, c.wide, frac_),
      two(*this, "TWO", Format::s(frac_ + 7, frac_ + 3),
          blocks::Constant::bits_for(Format::s(frac_ + 7, frac_ + 3), 2.0)),
      sme1(*this, "SmE1", Format::s(frac_ + 7, frac_ + 3), norm.z_in().format(), Format::s(frac_ + 7, frac_ + 3)),
      e3(*this, "E3", sme1.sum.format(), -3, e_format(frac_)), e5(*this, "E5", sme1.sum.format(), -5, e_format(frac_)),
      sme2(*this, "SmE2", e_format(frac_)), e2(*this, "E2", e_format(frac_), -2, e_format(frac_)),
      mxe(*this, "MxE", e_format(frac_), 2), rge(*this, "RgE", e_format(frac_)),
      dtw(*this, "DTW", t_format(frac_), 0, du_format(frac_)), du2(*this, "Du2", du_format(frac_), 1, du_format(frac_)),
      mxdu(*this, "MxDu", du_format(frac_), 2), rgdu(*this, "RgDu", du_format(frac_)),
      duone(*this, "DUONE", du_format(frac_), blocks::Constant::bits_for(du_format(frac_), 1.0)),
      cmpd(*this, "CMPD", du_format(frac_)), ez(*this, "EZ", e_format(frac_), 0),
      cd(*this, "CD", e_format(frac_), blocks::Constant::bits_for(e_format(frac_), c.d)),
      mxc(*this, "MxC", e_format(frac_), 2), cmp(*this, "CMP", e_format(frac_)), ctl(*this, "CTL", 4),
      one4(*this, "ONE4", Format::u(4, 0), 1), zero4(*this, "ZERO4", Format::u(4, 0), 0),
      decl(*this, "DECL", Format::u(4, 0)), cmpl(*this, "CMPL", Format::u(4, 0)),
      stk(*this, "STK", kStackDepth, clk, {&norm.rg2.x.q, &norm.rg2.y.q, &norm.rg2.z.q}, decl.sum,
          seq.control("STK.en"), seq.control("STK.pop")),
      cmpt(*this, "CMPT", Format::u(4, 0)), cts(*this, "CTS", 4),
      sms(*this, "SmS", s_format(frac_), du_format(frac_), s_format(frac_)),
      sone(*this, "SONE", s_format(frac_), blocks::Constant::bits_for(s_format(frac_), 1.0)),
      slim(*this, "SLIM", s_format(frac_), blocks::Constant::bits_for(s_format(frac_), 1.0) - 1),
      sms1(*this, "SmS1", s_format(frac_)), mxs(*this, "MxS", s_format(frac_), 2), rgs(*this, "RgS", s_format(frac_)),
      cmps(*this, "CMPS", s_format(frac_)), cmpn(*this, "CMPN", s_format(frac_)),
      li(*this, "LI", clk, {&norm.rg3.x.q, &norm.rg3.y.q, &norm.rg3.z.q}, {&norm.rg2.x.q, &norm.rg2.y.q, &norm.rg2.z.q},
         rgs.q, frac_),
      out(*this, "OUT", unit(frac_)) {
  seq.clk(clk);
  seq.start(this->start());

  // Δt = 1/(m − 1) and the pixel count.
  wire_delta_t_and_count(*this, seq.control("CT.en"));

  // The device's inputs: set-up (N_a, N_b), a halving (L, midpoint), the
  // next segment (R, STK's top).
  const Signal* na[] = {&nax, &nay, &naz};
  const Signal* nb[] = {&nbx, &nby, &nbz};
  for (std::size_t i = 0; i < 3; ++i) {
    // clang-format off
    mxa[i].in(0)(*na[i]); mxa[i].in(1)(norm.rg2[i].q); mxa[i].in(2)(norm.rg3[i].q);
    mxa[i].sel(seq.control("MxA.sel"));
    mxb[i].in(0)(*nb[i]); mxb[i].in(1)(norm.n(i)); mxb[i].in(2)(stk.top(i));
    mxb[i].sel(seq.control("MxB.sel"));
  }

  // Error estimate: E₀ = (2 − z₀)/8 + (2 − z₀)/32 from the set-up pair's z.
  sme1.a(two.y); sme1.b(norm.z_in()); sme1.subtracts(one.y);
  e3.x(sme1.sum); e5.x(sme1.sum);
  sme2.a(e3.y); sme2.b(e5.y); sme2.adds(zero.y);
  e2.x(rge.q);
  mxe.in(0)(sme2.sum); mxe.in(1)(e2.y); mxe.sel(seq.control("MxE.sel"));
  rge.clk(clk); rge.d(mxe.y); rge.en(seq.control("RgE.en")); rge.clr(zero.y);

  // Segment lengths: Du = Δt, doubled per level.
  dtw.x(prom.data);
  du2.x(rgdu.q);
  mxdu.in(0)(dtw.y); mxdu.in(1)(du2.y); mxdu.sel(seq.control("MxDu.sel"));
  rgdu.clk(clk); rgdu.d(mxdu.y); rgdu.en(seq.control("RgDu.en")); rgdu.clr(zero.y);
  cmpd.a(rgdu.q); cmpd.b(duone.y);

  // Comparison: stop when E < d, or (MxC passes 0) when Du = 1.
  mxc.in(0)(rge.q); mxc.in(1)(ez.y); mxc.sel(cmpd.eq);
  cmp.a(mxc.y); cmp.b(cd.y);

  // The walk: CTL, the stack, CTS.
  ctl.clk(clk); ctl.ld(stk.top_level()); ctl.load(seq.control("CTL.load")); ctl.en(seq.control("CTL.en"));
  ctl.up(seq.control("CTL.up")); ctl.clr(seq.control("CTL.clr"));
  decl.a(ctl.q); decl.b(one4.y); decl.subtracts(one.y);
  cmpl.a(ctl.q); cmpl.b(one4.y);
  cmpt.a(stk.top_level()); cmpt.b(zero4.y);
  cts.clk(clk); cts.ld(cts.q); cts.load(zero.y); cts.en(seq.control("CTS.en")); cts.up(seq.control("CTS.up"));
  cts.clr(seq.control("CTS.clr"));

  // Position within the segment.
  sms.a(rgs.q); sms.b(rgdu.q); sms.adds(zero.y);
  sms1.a(rgs.q); sms1.b(sone.y); sms1.subtracts(one.y);
  mxs.in(0)(sms.sum); mxs.in(1)(sms1.sum); mxs.sel(seq.control("MxS.sel"));
  rgs.clk(clk); rgs.d(mxs.y); rgs.en(seq.control("RgS.en")); rgs.clr(seq.control("RgS.clr"));
  cmps.a(slim.y); cmps.b(rgs.q);
  cmpn.a(sms.sum); cmpn.b(sone.y);
  // clang-format on

  for (std::size_t i = 0; i < 3; ++i) {
    out[i].clk(clk);
    out[i].d(li.n(i));
    out[i].valid(seq.control("OUT.valid"));
  }
  streams_into({&out.x, &out.y, &out.z}, seq.done);

  seq.status("Stop")(cmp.lt);
  seq.status("Leaf")(ctl.tc);
  seq.status("Lvl1")(cmpl.eq);
  seq.status("Last")(cts.tc);
  seq.status("Sge1")(cmps.lt);
  seq.status("Snlt1")(cmpn.lt);
  seq.status("TopLeaf")(cmpt.eq);
  seq.status("CT.tc")(ct.tc);
}

} // namespace hwsim::figures
