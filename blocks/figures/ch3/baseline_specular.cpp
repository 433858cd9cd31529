// baseline_specular netlist, reference and analyses.
//
// Formats (F = frac_bits, default 16; g = guard_bits, default 0):
//  - N_a, N_b, H: s2.F; the interpolator as baseline_norm's (v, Δv s3.(F+10),
//    Δt u1.(F+10), v cut to s3.(F+4) for the normaliser); N = v/|v| s2.F.
//  - MULH rounds each N_i·H_i half-even to s2.F; SmH sums them, saturating
//    (|N·H| ≤ 1 plus a few LSB).
//  - cos γ = max(0, N·H): CMP compares N·H with 0, BK passes it or zero.
//  - COSN: X and P in s2.(F+g), n u8.0 (exponents 0–255); W = RGP.
//  - ks u1.F; MUL3–MUL5 round W·ks half-even to u1.F.
//
// Timing: COSN samples cos γ and n on its start clock, so the interpolator
// steps to the next pixel on that same edge and the normaliser and N·H settle
// while COSN works. WG and WO hold the span's GO and OUT.we off while COSN is
// busy (a control gated by a status, as Fig. 3.2's WG): the `pix` instruction
// repeats until COSN is idle, then in one clock writes the last pixel's W
// (still in RGP during COSN's load clock) and starts the next pixel. A pixel
// every k = CosnUnit::clocks(n) clocks, m·k + 3 a span. A pixel a clock would
// take the powering unrolled into 8 pipelined passes of two multipliers (n ≤
// 255): 16 multipliers instead of 2 — the price of exact cos^n at full rate.
//
// The error, derived in tests/blocks/ch3_angular_test.cpp: N is off by a few LSB,
// cos γ by about √3 times that, and W = cos^n γ by up to n times cos γ's
// error (d(c^n)/dc = n·c^(n−1) ≤ n), plus COSN's own ½(n + bit length) LSB
// of s2.(F+g). Exact cos^n costs log2(n) bits of the cos γ word's accuracy.
#include "blocks/figures/ch3/baseline_specular.hpp"

#include "blocks/figures/ch3/specular_model.hpp"

namespace hwsim::figures {

namespace {

Format unit_f(int f) { return Format::s(f + 2, f); }
Format ks_f(int f) { return Format::u(f + 1, f); }

} // namespace

BaselineSpecular::BaselineSpecular(Simulator& sim, std::string name, const Config& c)
    : Device(sim, std::move(name)), frac_(c.frac), guard_(c.guard_bits), nax(*this, "nax", unit_f(frac_)),
      nay(*this, "nay", unit_f(frac_)), naz(*this, "naz", unit_f(frac_)), nbx(*this, "nbx", unit_f(frac_)),
      nby(*this, "nby", unit_f(frac_)), nbz(*this, "nbz", unit_f(frac_)), hx(*this, "hx", unit_f(frac_)),
      hy(*this, "hy", unit_f(frac_)), hz(*this, "hz", unit_f(frac_)), ksr(*this, "ksr", ks_f(frac_)),
      ksg(*this, "ksg", ks_f(frac_)), ksb(*this, "ksb", ks_f(frac_)), n(*this, "n", Format::u(8, 0)),
      m(*this, "m", Format::u(9, 0)), zero(*this, "ZERO", Format::bit(), 0), one(*this, "ONE", Format::bit(), 1),
      zc(*this, "ZC", unit_f(frac_), 0), seq(*this, "SEQ", c.program), one9(*this, "ONE9", Format::u(9, 0), 1),
      decm(*this, "DECM", Format::u(9, 0)),
      prom(*this, "PROM", Format::u(9, 0), BaselineNorm::t_format(frac_),
           reciprocal_words(BaselineNorm::t_format(frac_)), blocks::PastEnd::last_word),
      ct(*this, "CT", 9), smd(*this, "SmD", unit_f(frac_), unit_f(frac_), Format::s(frac_ + 3, frac_)),
      muld(*this, "MULD", Format::s(frac_ + 3, frac_), BaselineNorm::t_format(frac_), BaselineNorm::v_format(frac_),
           Quant::round_half_even, Overflow::saturate),
      naw(*this, "NAW", unit_f(frac_), 0, BaselineNorm::v_format(frac_)),
      va(*this, "VA", BaselineNorm::v_format(frac_), Overflow::saturate),
      vt(*this, "VT", BaselineNorm::v_format(frac_), 0, Format::s(frac_ + 7, frac_ + 4)),
      norm(*this, "NORM", clk, {&vt.x.y, &vt.y.y, &vt.z.y}, frac_, c.seed_bits, c.nr),
      mulh(*this, "MULH", unit_f(frac_), unit_f(frac_), unit_f(frac_), Quant::round_half_even, Overflow::saturate),
      smh(*this, "SmH", unit_f(frac_), 3, unit_f(frac_), Overflow::saturate), cmp(*this, "CMP", unit_f(frac_)),
      bk(*this, "BK", unit_f(frac_)),
      cosn(*this, "COSN", unit_f(frac_), unit_f(frac_ + guard_), n.format(), c.cosn_program),
      wg(*this, "WG", Format::bit(), 2), wo(*this, "WO", Format::bit(), 2), msl(*this, "MSL", Format::bit(), 2),
      mul3(*this, "MUL3", unit_f(frac_ + guard_), ks_f(frac_), ks_f(frac_), Quant::round_half_even, Overflow::saturate),
      mul4(*this, "MUL4", unit_f(frac_ + guard_), ks_f(frac_), ks_f(frac_), Quant::round_half_even, Overflow::saturate),
      mul5(*this, "MUL5", unit_f(frac_ + guard_), ks_f(frac_), ks_f(frac_), Quant::round_half_even, Overflow::saturate),
      out(*this, "OUT", unit_f(frac_ + guard_)), outs(*this, "OUTS", ks_f(frac_)) {
  for (Signal* s : {&nax, &nay, &naz, &nbx, &nby, &nbz, &hx, &hy, &hz, &ksr, &ksg, &ksb, &n, &m}) s->set_external();
  seq.clk(clk);
  seq.start(start());
  // The gates: a control passes only while COSN is idle (sel = busy picks ZERO).
  const Signal& busy = cosn.seq.busy;
  // clang-format off
  wg.in(0)(seq.control("GO")); wg.in(1)(zero.y); wg.sel(busy);
  wo.in(0)(seq.control("OUT.we")); wo.in(1)(zero.y); wo.sel(busy);
  // The span's interpolator, as baseline_norm's.
  wire_delta_t_and_count(*this, wg.y);
  wire_interpolator(*this, wg.y);
  const Signal* h[] = {&hx, &hy, &hz};
  for (std::size_t i = 0; i < 3; ++i) {
    mulh[i].clk(clk); mulh[i].a(norm.n(i)); mulh[i].b(*h[i]);
    smh.in(static_cast<unsigned>(i))(mulh[i].p);
  }
  cmp.a(smh.sum); cmp.b(zc.y);
  bk.d(smh.sum); bk.open(cmp.gt);
  cosn.connect(clk, wg.y, bk.y, n);
  // `more`: with CT = 0 (the last pixel to start) it is COSN's busy, else 1.
  msl.in(0)(one.y); msl.in(1)(busy); msl.sel(ct.tc);
  const Signal* ks[] = {&ksr, &ksg, &ksb};
  blocks::Multiplier* mul[] = {&mul3, &mul4, &mul5};
  for (std::size_t i = 0; i < 3; ++i) {
    mul[i]->clk(clk); mul[i]->a(cosn.result()); mul[i]->b(*ks[i]);
    outs[i].clk(clk); outs[i].d(mul[i]->p); outs[i].valid(wo.y);
  }
  out.clk(clk); out.d(cosn.result()); out.valid(wo.y);
  // clang-format on
  seq.status("more")(msl.y);
  seq.status("COSN.busy")(busy);
}

} // namespace hwsim::figures
